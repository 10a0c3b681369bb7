#pragma once
/// The episode's own thread of work: it owns the Environment and the Episode and runs every
/// stage there. Rendering contexts (EGL) belong to the thread that made them, so the scene is
/// created, captured from and destroyed on this object's thread only.
#include "widgets/views/RecordView.h"
#include "core/episode/Episode.h"
#include "core/policy/StepGate.h"
#include "widgets/session/EpisodeMetaTypes.h"

#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QString>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace adarpg::widgets {

/// Makes the scene of `task` for `seed`. Called on the worker thread; may throw.
using EnvironmentFactory = std::function<std::unique_ptr<Environment>(const std::string& task, std::uint64_t seed)>;

/// Registers the types the worker's signals carry across threads (idempotent).
void registerEpisodeMetaTypes();

class EpisodeWorker : public QObject {
  Q_OBJECT
public:
  /// `config` is the template of every episode; start() sets its seed.
  EpisodeWorker(EnvironmentFactory factory, Backends backends, EpisodeConfig config);
  ~EpisodeWorker() override;

  /// Thread-safe. Stops a running execute stage and any run-to-end at their next check;
  /// used when the window closes so that the thread can finish promptly.
  void requestStop() { closing_ = true; }
  /// Thread-safe. Cancels the running stage now (a policy stops at its next check; the next
  /// step judges) and ends a run-to-end. Cleared by the next request.
  void requestCancel() { cancel_ = true; }
  /// Thread-safe. Ends a run-to-end after the running stage. Cleared by the next request.
  void requestPause() { pause_ = true; }
  /// Thread-safe. An emergency stop: cancels like requestCancel() and, for an arm in process,
  /// asks it to stop at its next control tick (from the step observer) and hold. recordStop()
  /// then writes it into the record.
  void requestEmergencyStop(const std::string& reason);
  /// Thread-safe. The gate every skill call of this worker's episodes passes (step mode of the
  /// execute stage: EpisodeSession turns stepping on and lets calls go from the GUI thread).
  const std::shared_ptr<StepGate>& stepGate() const { return gate_; }

public Q_SLOTS:
  /// Replaces the current episode with a new one (the old scene is destroyed first).
  void start(const QString& task, quint64 seed);
  /// Re-runs `record` in a fresh scene of its task and seed with `config` (rerunConfig(),
  /// rerunFromStage()) and runs it to the end, or until paused or stopped.
  void rerun(const adarpg::EpisodeRecord& record, const adarpg::EpisodeConfig& config);
  /// Closes the current episode and its scene without announcing it (a record folder is shown
  /// in its place).
  void close();
  /// Runs the next stage.
  void step();
  /// Runs the remaining stages.
  void runToEnd();
  void setDescription(const QString& text);
  void setPolicyCode(const QString& code);
  /// The backends and template of the episodes started from now on (the open one keeps its own).
  void reconfigure(const adarpg::Backends& backends, const adarpg::EpisodeConfig& config);
  /// Replaces the grounded box with the operator's and segments it again at once.
  void setBox(const adarpg::Box& box);
  /// Records the emergency stop in the open episode's safety events (after the stage it ended)
  /// and clears it, so later motions run again.
  void recordStop(const QString& reason);

Q_SIGNALS:
  /// The previous episode and its scene are gone (emitted by start() before building anew).
  void episodeClosed();
  /// Records travel as prepared views (RecordView): copied and converted on this thread, so
  /// the GUI thread only takes a reference.
  void episodeStarted(const adarpg::widgets::SharedRecordView& view, adarpg::Stage next);
  void stageStarted(adarpg::Stage stage);
  /// After each stage, with a copy of the whole record and the stage that runs next.
  void stageFinished(adarpg::Stage stage, const adarpg::widgets::SharedRecordView& view, adarpg::Stage next);
  /// After an operator edit changed the record.
  void recordEdited(const adarpg::widgets::SharedRecordView& view, adarpg::Stage next);
  /// Each skill call while the policy executes.
  void skillEvent(const adarpg::SkillEvent& event);
  /// In step mode: the policy's next skill call, at 1-based `line`, waits for the operator.
  void callWaiting(int line, const QString& skill);
  /// A failure, with the stage (or "episode"/"edit") it belongs to.
  void errorOccurred(const QString& stage, const QString& message);
  /// A line worth logging that is not a failure (the policy's own log lines).
  void message(const QString& stage, const QString& text);
  /// The scene's shapes: after building it, after each stage, and while the policy executes
  /// at most kSceneRateHz times a second (sampled between physics steps, never waited on)
  /// and after every skill call.
  void sceneChanged(const adarpg::SceneSnapshot& snapshot);
  /// Emitted once at the end of every slot call; the GUI counts these to know it is idle.
  void requestFinished();

public:
  static constexpr int kSceneRateHz = 15;

private:
  /// Builds the scene of `task`/`seed` and an episode over it with `config`.
  bool open(const QString& task, quint64 seed, EpisodeConfig config);
  bool runOneStage();
  /// Runs stages until the episode ends, or a pause or stop is asked for.
  void runStages();
  void publishScene();
  bool haveEpisode();
  /// The view of the current record, reusing the last view's images where they still apply.
  SharedRecordView shareRecord();

  EnvironmentFactory factory_;
  Backends backends_;
  EpisodeConfig config_;
  // Declared before the episode: the episode refers to it and must go first.
  std::unique_ptr<Environment> env_;
  std::unique_ptr<Episode> episode_;
  bool stopped() const { return closing_ || cancel_; }
  void beginRequest() {
    cancel_ = false;
    pause_ = false;
  }
  std::atomic<bool> closing_{false}, cancel_{false}, pause_{false};
  std::atomic<bool> emergency_{false}; ///< an emergency stop not yet passed to the arm in process
  std::mutex emergencyMutex_;
  std::string emergencyReason_; ///< guarded by emergencyMutex_
  QElapsedTimer sinceScene_;
  SharedRecordView lastView_; ///< touched on this object's thread only
  std::shared_ptr<StepGate> gate_ = std::make_shared<StepGate>();
};

} // namespace adarpg::widgets
