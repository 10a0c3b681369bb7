#pragma once
/// The Annotate workspace's content: the annotation workbench (made on first use, as the main
/// window's central widget there), Open object/URDF… with its link picker, the sampling of the
/// picked link off the GUI thread, and the episode's part cloud opened by Annotate this part.
#include "core/affordance/ModelLinkSource.h"

#include <QObject>
#include <QString>

class QAction;
class QWidget;

namespace adarpg::widgets {

class AnnotationWorkbench;
class LinkPickerDialog;

class AnnotateWorkspace : public QObject {
  Q_OBJECT
public:
  /// `window` parents the workbench and the dialog; `source` reads and samples models.
  AnnotateWorkspace(ModelLinkSource source, QWidget* window);
  ~AnnotateWorkspace() override;

  /// The workbench, made on first use.
  AnnotationWorkbench* workbench();
  bool hasWorkbench() const { return workbench_ != nullptr; }

  /// Open object/URDF… (Ctrl+U): shows the link picker.
  QAction* openModelAction() const { return openModel_; }
  /// The link picker, made on first use (null before).
  LinkPickerDialog* linkPicker() const { return picker_; }
  LinkPickerDialog* showLinkPicker();

  /// Samples `link` of `model` off the GUI thread and opens it in the workbench; a failure is
  /// shown in the workbench's panel and reported (errorOccurred).
  void sampleLink(const QString& model, const QString& link, const LinkSurfaceOptions& options);
  /// A link is being sampled.
  bool sampling() const { return sampling_; }
  /// Opens a cloud the console already has (the episode's part cloud) in the workbench.
  bool openPart(const PartCloud& cloud, const QString& what);

  void retranslate();

Q_SIGNALS:
  /// The workbench was made (once).
  void workbenchMade(adarpg::widgets::AnnotationWorkbench* workbench);
  /// A sampled link was opened (`what`: "<model>:<link>").
  void linkOpened(const QString& what);
  void message(const QString& stage, const QString& text);
  void errorOccurred(const QString& stage, const QString& message);

private:
  ModelLinkSource source_;
  QWidget* window_ = nullptr;
  AnnotationWorkbench* workbench_ = nullptr;
  LinkPickerDialog* picker_ = nullptr;
  QAction* openModel_ = nullptr;
  bool sampling_ = false;
};

} // namespace adarpg::widgets
