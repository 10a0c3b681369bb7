#pragma once
/// The scene view: the simulated world (arm, object, table) drawn from its primitive shapes,
/// updated live from the episode thread while the policy runs. Orbit, pan and zoom as in every
/// 3D view of the console.
#include "core/robot/SceneSnapshot.h"

#include <QWidget>

#include <memory>
#include <string>

namespace adarpg::widgets {

class StatusLine;
class VtkView;

class SceneView : public QWidget {
  Q_OBJECT
public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  int shapeCount() const { return shapeCount_; }
  /// Snapshots shown since the view was made (a test sees the view move).
  int updateCount() const { return updates_; }
  double shownTime() const { return time_; }
  VtkView* view() const { return view_; }

public Q_SLOTS:
  /// Replaces the picture with `snapshot` (shapes are rebuilt only when the set changes).
  void showSnapshot(const adarpg::SceneSnapshot& snapshot);
  void clear();

protected:
  void changeEvent(QEvent* event) override;

private:
  void updateInfo();

  struct Actors;
  std::unique_ptr<Actors> d;
  VtkView* view_ = nullptr;
  StatusLine* info_ = nullptr;
  std::string key_; ///< the shapes on screen: rebuilt when this changes, else only moved
  int shapeCount_ = 0;
  int updates_ = 0;
  double time_ = 0;
};

} // namespace adarpg::widgets
