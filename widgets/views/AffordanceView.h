#pragma once
/// The affordance 3D view: the part cloud coloured by its affordance scores (colour bar with
/// the grasp threshold marked), the chosen grasp pose as a gripper glyph, and the whole scene
/// (the depth image back-projected) dimmed around it. Orbit, pan and zoom with the mouse
/// (trackball camera); a click on a part point reads its score.
#include "core/episode/Episode.h"

#include <QWidget>

#include <memory>
#include <optional>

class QAction;
class QHBoxLayout;

namespace adarpg::widgets {

class StatusLine;
class VtkView;

class AffordanceView : public QWidget {
  Q_OBJECT
public:
  explicit AffordanceView(QWidget* parent = nullptr);
  ~AffordanceView() override;

  /// Shows the record's part cloud, scores, grasp and scene (each may be absent).
  void showRecord(const EpisodeRecord& record);
  /// The same for a shared record: the render thread reads the frame from it, nothing is copied.
  void showRecord(std::shared_ptr<const EpisodeRecord> record);
  /// Shows a part cloud directly (measurements, tests); `scores` may be empty.
  void showPart(const PartCloud& cloud, const std::vector<float>& scores, const std::optional<Pose>& grasp);
  /// The score a point needs to count for the grasp; marked on the colour bar.
  void setThreshold(double threshold);
  double threshold() const { return threshold_; }

  int partPointCount() const;
  int scenePointCount() const;
  bool hasGrasp() const;
  /// "point i: score s at (x, y, z) m", as shown after picking point `index`.
  QString describePoint(int index) const;
  /// Selects point `index` as a pick would (shown under the view); -1 clears.
  void selectPoint(int index);
  int selectedPoint() const { return selected_; }
  VtkView* view() const { return view_; }
  /// The heatmap colour of `score` (the colour bar's lookup table).
  QColor heatColour(double score) const;
  /// The part of the view the clouds are drawn in, left of the colour bar and its threshold
  /// annotation, in this widget's coordinates.
  QRect cloudArea() const;
  /// A button for `action` beside the line under the view (Annotate this part).
  void addFooterAction(QAction* action);

Q_SIGNALS:
  void pointPicked(int index, double score);

protected:
  void changeEvent(QEvent* event) override;

private:
  void updateInfo();
  /// Sends the part to the render thread when it differs from what is shown; true if so.
  bool updatePart(const PartCloud& cloud, const std::vector<float>& scores, const std::optional<Pose>& grasp);

  struct Pipeline; ///< VTK objects, used on the view's render thread
  std::unique_ptr<Pipeline> d;
  struct Heatmap; ///< a copy of the colour bar's table, for heatColour() here
  std::unique_ptr<Heatmap> heat_;
  std::vector<Eigen::Vector3f> points_; ///< the part shown, for describePoint()
  std::vector<float> values_;
  int scenePoints_ = 0;
  bool hasGrasp_ = false;
  std::string sceneKey_;
  VtkView* view_ = nullptr;
  StatusLine* info_ = nullptr;
  QHBoxLayout* footer_ = nullptr;
  double threshold_ = 0.5;
  int selected_ = -1;
  std::string shownKey_; ///< what is on screen, so that unchanged records are not rebuilt
};

} // namespace adarpg::widgets
