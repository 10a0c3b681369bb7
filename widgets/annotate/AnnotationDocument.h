#pragma once
/// The part open in the annotation workbench, without any widget: the annotation session, its
/// undo stack (every box, surface and brush step is one command) and where the part goes when
/// saved. The workbench drives it; tests drive it the same way without a display.
#include "core/affordance/AnnotationSession.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>

namespace adarpg::widgets {

struct AnnotationCamera;

class AnnotationDocument : public QObject {
  Q_OBJECT
public:
  explicit AnnotationDocument(QObject* parent = nullptr);
  ~AnnotationDocument() override;

  /// Opens `cloud` (from an episode, a file, a URDF link) named `what`; a saved part records
  /// `source` (empty: "annotated:<what>"). On a cloud that cannot be annotated, emits failed()
  /// and keeps what was open; returns whether it opened.
  bool openCloud(const PartCloud& cloud, const QString& what, const QString& source = {});
  /// Opens a .ply/.pcd file or a record folder.
  bool openCloudFile(const QString& path);
  /// Opens part `json` of the part set `dir` to review or correct it: saving replaces it.
  bool openDatasetPart(const QString& dir, const QString& json);

  bool isOpen() const { return session_ != nullptr; }
  /// The session; only while isOpen().
  const AnnotationSession& session() const { return *session_; }
  QString what() const { return what_; }
  QUndoStack* undoStack() { return &undo_; }

  /// The oriented box fitted to the points, keeping the surface's face. One undo step.
  void fitBox();
  /// The surface is face `face` (0-5) of the current box. One undo step.
  void chooseFace(int face);
  /// A freely placed surface plane. One undo step.
  void placePlane(const SurfacePlane& plane);
  /// The box moved, turned or resized (the surface follows its face). One undo step; none when
  /// the box is where it was. Ends a preview: the step goes from the box before it.
  void setBox(const PartBox& box);
  /// The box as it is while the operator still drags it: the labels follow, no undo step is
  /// made. setBox() ends the drag with one step; any other edit, undo or opening ends it too.
  void previewBox(const PartBox& box);
  /// Whether previewBox() is showing a box that no undo step holds yet.
  bool previewing() const { return previewing_; }
  /// Forces on (`add`) or off every point drawn within `radius` pixels of `centre` in a view of
  /// `size` seen through `camera`. One undo step; returns the number of points it changed.
  int brush(const AnnotationCamera& camera, const QSize& size, const QPointF& centre, double radius, bool add);

  /// Part set folder, category and kind the next save uses.
  void setTarget(const QString& dir, const QString& category, const QString& kind);
  QString targetDir() const { return dir_; }
  QString category() const { return category_; }
  QString kind() const { return kind_; }
  /// The part set entry being corrected (empty for a new part).
  QString replacing() const { return replacing_; }

  /// Writes the part into the target folder (a new entry, or the one being corrected).
  /// Returns the JSON file's path; on an error emits failed() and returns an empty string.
  QString save();

Q_SIGNALS:
  /// Another part was opened (a new cloud); changed() follows.
  void opened();
  /// The part, the box, the surface or the labels changed.
  void changed();
  /// Something the operator asked for could not be done; the message names the file or field.
  void failed(const QString& message);
  /// A part was written to `jsonPath`.
  void saved(const QString& jsonPath);

private:
  friend class AnnotationEditCommand;
  void applyEdit(const AnnotationEdit& edit, const QString& text);
  AnnotationEdit applyNow(const AnnotationEdit& edit);
  /// The edit that puts the box and surface as they are with `box` (the surface follows its face).
  AnnotationEdit boxEdit(const PartBox& box) const;
  /// Gives the box back as it was before previewBox(), without a signal.
  void endPreview();
  bool adopt(std::unique_ptr<AnnotationSession> session);

  std::unique_ptr<AnnotationSession> session_;
  QUndoStack undo_;
  bool previewing_ = false;
  AnnotationEdit beforePreview_; ///< undoes the preview
  QString what_, dir_, category_, kind_, replacing_;
};

} // namespace adarpg::widgets
