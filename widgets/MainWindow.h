#pragma once
/// The console's main window: the camera view in the middle and one dock per artifact
/// (description, policy, stages, skill calls, log). It only builds and wires the parts;
/// each panel is its own class and the episode runs on EpisodeSession's thread.
#include "EpisodeWorker.h"

#include <QMainWindow>
#include <QStringList>

namespace adarpg::widgets {

class CameraView;
class DescriptionPanel;
class EpisodeSession;
class EpisodeStatusBar;
class EpisodeToolBar;
class LogPanel;
class PolicyPanel;
class SkillCallsPanel;
class StageListPanel;

/// What the console runs episodes with; the app fills it in.
struct ConsoleSetup {
  EnvironmentFactory environment; ///< called on the episode thread
  Backends backends;
  EpisodeConfig config;           ///< template of every episode (variant, skill parameters)
  QStringList tasks{QStringLiteral("bottle")};
};

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(ConsoleSetup setup, QWidget* parent = nullptr);
  ~MainWindow() override;

  EpisodeSession& session() const { return *session_; }
  /// Selects `task` and `seed` in the toolbar and starts that episode.
  void startEpisode(const QString& task, quint64 seed);

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  QDockWidget* addDock(QWidget* content, const QString& title, const QString& objectName, Qt::DockWidgetArea area);
  void connectSession();
  void showRecord(const EpisodeRecord& record, Stage next);
  void updateActions();
  void restoreSettings();
  void saveSettings() const;

  EpisodeSession* session_ = nullptr;
  CameraView* camera_ = nullptr;
  DescriptionPanel* description_ = nullptr;
  PolicyPanel* policy_ = nullptr;
  StageListPanel* stages_ = nullptr;
  SkillCallsPanel* skillCalls_ = nullptr;
  LogPanel* log_ = nullptr;
  QDockWidget* logDock_ = nullptr;
  EpisodeToolBar* toolBar_ = nullptr;
  EpisodeStatusBar* statusBar_ = nullptr;
};

} // namespace adarpg::widgets
