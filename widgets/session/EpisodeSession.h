#pragma once
/// The GUI thread's handle on the episode: it owns the worker thread, forwards requests to
/// it without blocking, keeps the latest copy of the record and knows whether work is pending.
#include "widgets/session/EpisodeWorker.h"
#include "core/episode/EpisodeRerun.h"

#include <QObject>

#include <optional>

class QThread;

namespace adarpg::widgets {

class SessionActivity;

class EpisodeSession : public QObject {
  Q_OBJECT
public:
  EpisodeSession(EnvironmentFactory factory, Backends backends, EpisodeConfig config, QObject* parent = nullptr);
  /// Stops a running stage and waits for the worker thread, which destroys the scene.
  ~EpisodeSession() override;

  /// True while a request has been sent and not yet finished.
  bool busy() const { return pending_ > 0; }
  /// The session's work in flight (this one's requests, folders, backends) and whether a
  /// record is shown, for the actions that wait for it.
  SessionActivity& activity() const { return *activity_; }
  bool hasEpisode() const { return hasEpisode_; }
  /// True when the record shown came from a record folder (no live episode behind it).
  bool isLoaded() const { return loaded_; }
  /// A live episode or a loaded record: something to show, save and re-run.
  bool hasRecord() const { return hasEpisode_ || loaded_; }
  /// The latest record the worker reported (empty before the first episode).
  const EpisodeRecord& record() const { return *view_->record; }
  /// The latest record with its images prepared for the panels (never null).
  const SharedRecordView& view() const { return view_; }
  /// The template new episodes start from (skill parameters, variant).
  const EpisodeConfig& config() const { return config_; }
  /// The stage the next step runs.
  Stage next() const { return next_; }
  /// A skill call the policy made in step mode that waits for step() (or runToEnd()).
  struct WaitingCall {
    int line = 0;
    QString skill;
  };
  const std::optional<WaitingCall>& waitingCall() const { return waiting_; }

public Q_SLOTS:
  void start(const QString& task, quint64 seed);
  /// Runs the next stage; at the execute stage, one skill call: the first step starts the
  /// policy, which waits before its first call, and each later one lets the waiting call go.
  void step();
  /// Runs the remaining stages; a waiting skill call and all later ones go without stepping.
  void runToEnd();
  void setDescription(const QString& text);
  void setPolicyCode(const QString& code);
  /// New episodes (and re-runs) use `backends` and `config`; the open episode keeps its own.
  void reconfigure(const adarpg::Backends& backends, const adarpg::EpisodeConfig& config);
  /// Replaces the grounded box and segments again (EpisodeWorker::setBox).
  void setBox(const adarpg::Box& box);
  /// Re-runs the current record from `from` in a fresh scene (rerunFromStage()), to the end.
  void rerunFrom(adarpg::Stage from);
  /// Re-runs the current record with an operator's edit (rerunConfig()), to the end. A bad
  /// edit (an empty box) is reported through errorOccurred and nothing runs.
  void rerunWith(const adarpg::EpisodeEdit& edit);
  /// Shows `record` (read from a record folder) in place of the live episode, which closes.
  void showLoaded(const adarpg::EpisodeRecord& record);
  /// Take effect at once (not queued): cancel the running stage / end a run after it.
  void stop();
  /// Ends a run after the running stage; while the policy executes it also holds the next
  /// skill call, which then waits for step() as in step mode.
  void pause();
  /// Emergency stop: cancels at once like stop(), stops an arm in process at its next control
  /// tick and holds it, and records the stop and `reason` in the episode's safety events. (A
  /// robot behind the bridge is stopped by RobotLink::emergencyStop() on its control channel.)
  void emergencyStop(const QString& reason);
  /// On (a real robot): the first skill call of each episode's execute stage waits for
  /// confirmMotion() even under Run.
  void setConfirmFirstMotion(bool on) { confirmFirst_ = on; }
  bool confirmsFirstMotion() const { return confirmFirst_; }
  /// Step mode for skill calls: on, every skill call of the execute stage waits for step(),
  /// under Run too (a real arm's default). Turning it on holds the next call of a running
  /// policy; turning it off lets nothing go by itself: Run then lets the rest go.
  void setStepCalls(bool on);
  bool stepsCalls() const { return stepCalls_; }
  /// True while the first motion of this episode waits for the operator's confirmation.
  bool motionNeedsConfirmation() const { return confirmFirst_ && !motionConfirmed_ && waiting_.has_value(); }
  /// Lets the waiting first motion go, and the rest of a run after it (in step mode, that call alone).
  void confirmMotion();

Q_SIGNALS:
  void busyChanged(bool busy);
  void episodeStarted(const adarpg::EpisodeRecord& record);
  /// Whenever the record changes: a new episode, a finished stage, an edit.
  void recordChanged(const adarpg::EpisodeRecord& record, adarpg::Stage next);
  void stageStarted(adarpg::Stage stage);
  void stageFinished(adarpg::Stage stage, const adarpg::EpisodeRecord& record);
  /// The judge has run: the episode is over.
  void episodeFinished(const adarpg::EpisodeRecord& record);
  void skillEvent(const adarpg::SkillEvent& event);
  /// A skill call waits for the operator (waitingCall()); or, with `line` 0, none waits now.
  void callWaitingChanged(int line, const QString& skill);
  void errorOccurred(const QString& stage, const QString& message);
  void message(const QString& stage, const QString& text);
  void sceneChanged(const adarpg::SceneSnapshot& snapshot);

private:
  template <class F>
  void post(F&& call);
  void rerun(const EpisodeConfig& config);
  void finishRequest();
  void adopt(SharedRecordView view, Stage next);
  /// Step mode off (a waiting call goes) and the waiting call forgotten.
  void freeRun();
  /// freeRun(), except that a first motion still to be confirmed keeps waiting for it, and in
  /// step mode every call does.
  void runFreelyAfterConfirmation();
  void clearWaiting();
  void setShown(bool hasEpisode, bool loaded);

  SessionActivity* activity_ = nullptr;
  QThread* thread_ = nullptr;
  EpisodeWorker* worker_ = nullptr;
  int pending_ = 0;
  bool hasEpisode_ = false;
  bool loaded_ = false;
  EpisodeConfig config_;  ///< the template every episode starts from
  SharedRecordView view_; ///< shared with the worker's thread, which made it; never modified
  Stage next_ = Stage::Capture;
  bool executing_ = false; ///< the execute stage has started and not finished
  std::optional<WaitingCall> waiting_;
  bool confirmFirst_ = false;
  bool motionConfirmed_ = false; ///< this episode's first motion was confirmed (or stepped)
  bool stepCalls_ = false;       ///< step mode: every skill call waits for step()
};

} // namespace adarpg::widgets
