#pragma once
/// The console's main window: one dock per view (Camera, Reasoning, Affordance 3D, Policy
/// editor, Scene, Timeline, Log) in the Episode workspace, the annotation workbench in the
/// Annotate workspace (Workspaces.h), the episode and workspace toolbars and the menus. It only builds and wires
/// the parts; each panel is its own class, each user action beyond wiring is a small
/// "reaction" class, and the episode runs on EpisodeSession's thread.
#include "widgets/session/EpisodeWorker.h"
#include "widgets/reactions/SettingsReaction.h"
#include "widgets/window/Workspaces.h"
#include "core/affordance/ModelLinkSource.h"
#include "core/episode/BackendFactory.h"

#include <QMainWindow>
#include <QStringList>

#include <map>

class QMenu;

namespace adarpg::widgets {

class AffordanceTrainingDialog;
class AffordanceView;
class AnnotatePartReaction;
class AnnotateWorkspace;
class BenchmarkReaction;
class BenchmarkRunDialog;
class CameraPanel;
class CameraView;
class EpisodeSession;
struct EpisodeMoment;
class EpisodeStatusBar;
class EpisodeToolBar;
class LanguageMenu;
class LogPanel;
class NewEpisodeReaction;
class PolicyPanel;
class ReasoningPanel;
class RecordFolderReaction;
class RerunReaction;
class RobotReaction;
class SettingsReaction;
class SceneView;
class TimelinePanel;

/// What the console runs episodes with; the app fills it in.
struct ConsoleSetup {
  EnvironmentFactory environment; ///< called on the episode thread
  Backends backends;
  EpisodeConfig config; ///< template of every episode (variant, skill parameters)
  QStringList tasks{QStringLiteral("bottle")};
  BackendMaker makeBackends = adarpg::makeBackends; ///< for Settings and New episode with backends
  ModelLinkSource modelLinks; ///< reads and samples models for Open object/URDF… (the simulator's)
};

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  /// The docks, by the objectName saveState() restores them by.
  enum class Dock { Camera, Reasoning, Affordance, Policy, Scene, Timeline, Log };

  explicit MainWindow(ConsoleSetup setup, QWidget* parent = nullptr);
  ~MainWindow() override;

  EpisodeSession& session() const { return *session_; }
  /// Selects `task` and `seed` in the toolbar and starts that episode.
  void startEpisode(const QString& task, quint64 seed);
  QDockWidget* dock(Dock which) const { return docks_.at(which); }
  AffordanceView* affordanceView() const { return affordance_; }
  CameraView* cameraView() const { return camera_; }
  /// The Episode and Annotate workspaces: the current one, the switch, their layouts.
  WorkspaceSwitcher* workspaces() const { return workspaces_; }
  /// The Annotate workspace's workbench, link picker and sampling.
  AnnotateWorkspace* annotateWorkspace() const { return annotate_; }
  /// Annotate this part: the affordance view's part cloud into the Annotate workspace.
  AnnotatePartReaction* annotatePart() const { return annotatePart_; }
  SceneView* sceneView() const { return scene_; }
  /// Open and save of episode record folders (File menu).
  RecordFolderReaction* recordFolders() const { return folders_; }
  /// The settings dialog's action and what applies its values.
  SettingsReaction* settingsReaction() const { return settings_; }
  /// Episode > New episode with backends… and what its OK does.
  NewEpisodeReaction* newEpisodeReaction() const { return newEpisode_; }
  /// Connect to robot, Emergency stop (Esc) and Confirm motion.
  RobotReaction* robot() const { return robot_; }
  /// File > Open benchmark result and its window.
  BenchmarkReaction* benchmark() const { return benchmark_; }
  /// Tools > Train affordance model: the dialog, made on first use (null before).
  AffordanceTrainingDialog* trainingDialog() const { return training_; }
  /// Shows the training dialog (making it on first use).
  AffordanceTrainingDialog* showTrainingDialog();
  /// Tools > Run benchmark: the dialog, made on first use (null before).
  BenchmarkRunDialog* benchmarkRunDialog() const { return benchmarkRun_; }
  /// Shows the benchmark dialog (making it on first use).
  BenchmarkRunDialog* showBenchmarkRunDialog();
  /// A failure from a loop, a worker or start-up: into the log, which comes forward; never a
  /// dialog.
  void reportError(const QString& stage, const QString& message);

protected:
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;

private:
  void buildDocks();
  void buildWorkspaces(ModelLinkSource modelLinks);
  /// The episode docks' default sizes at the window's size.
  void sizeEpisodeDocks();
  void buildMenus();
  /// The record the affordance view shows now (live or looked back at).
  void showAffordance(std::shared_ptr<const EpisodeRecord> record);
  /// Shows the actions of workspace `w` (File menu) and hides the other's.
  void showWorkspaceActions(Workspace w);
  void connectSession();
  void showRecord(const EpisodeRecord& record, Stage next);
  /// The camera and affordance views at a clicked stage or skill call (EpisodeMoment.h).
  void showMoment(const EpisodeMoment& moment, const QString& text);
  void showStageMoment(Stage s);
  void showCallMoment(int index);
  /// Applies edited code or description: to the live episode while its stage is still ahead,
  /// otherwise by re-running the episode with the edit in a fresh scene.
  void applyCode(const QString& code);
  void applyDescription(const QString& text);
  void applyBox(const Box& box);
  /// The arm has acted (or the record was loaded): edits need a re-run.
  bool editsNeedRerun() const;

  void updateActions();
  /// Nothing may start: a stage runs, a record folder is being read or backends are being made
  /// (SessionActivity::startsNothing).
  bool startsNothing() const;
  void retranslate();
  void restoreSettings();
  void saveSettings();

  EpisodeSession* session_ = nullptr;
  CameraPanel* cameraPanel_ = nullptr;
  CameraView* camera_ = nullptr;
  ReasoningPanel* reasoning_ = nullptr;
  AffordanceView* affordance_ = nullptr;
  PolicyPanel* policy_ = nullptr;
  SceneView* scene_ = nullptr;
  TimelinePanel* timeline_ = nullptr;
  LogPanel* log_ = nullptr;
  EpisodeToolBar* toolBar_ = nullptr;
  RerunReaction* rerun_ = nullptr;
  RecordFolderReaction* folders_ = nullptr;
  SettingsReaction* settings_ = nullptr;
  NewEpisodeReaction* newEpisode_ = nullptr;
  BenchmarkReaction* benchmark_ = nullptr;
  RobotReaction* robot_ = nullptr;
  EpisodeStatusBar* statusBar_ = nullptr;
  WorkspaceSwitcher* workspaces_ = nullptr;
  AnnotateWorkspace* annotate_ = nullptr;
  AnnotatePartReaction* annotatePart_ = nullptr;
  std::map<Dock, QDockWidget*> docks_;
  QMenu* fileMenu_ = nullptr;
  QMenu* episodeMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QMenu* toolsMenu_ = nullptr;
  QAction* train_ = nullptr;
  AffordanceTrainingDialog* training_ = nullptr;
  QAction* runBenchmark_ = nullptr;
  BenchmarkRunDialog* benchmarkRun_ = nullptr;
  QStringList tasks_; ///< the tasks the toolbar offers; the benchmark dialog offers them too
  QMenu* helpMenu_ = nullptr;
  LanguageMenu* languageMenu_ = nullptr;
  QAction* quit_ = nullptr;
  QAction* shortcuts_ = nullptr;
};

} // namespace adarpg::widgets
