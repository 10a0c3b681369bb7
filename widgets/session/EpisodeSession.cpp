#include "widgets/session/EpisodeSession.h"

#include "widgets/session/SessionActivity.h"
#include "widgets/session/StageRerun.h"
#include "widgets/session/ThreadPriority.h"

#include <QThread>

#include <exception>

namespace adarpg::widgets {

EpisodeSession::EpisodeSession(EnvironmentFactory factory, Backends backends, EpisodeConfig config, QObject* parent)
    : QObject(parent), config_(config), view_(makeRecordView(EpisodeRecord{})) {
  registerEpisodeMetaTypes();
  activity_ = new SessionActivity(this);
  thread_ = new QThread(this);
  thread_->setObjectName(QStringLiteral("episode"));
  worker_ = new EpisodeWorker(std::move(factory), std::move(backends), std::move(config));
  worker_->moveToThread(thread_);
  // Deleted on its own thread as the thread ends, so the scene never leaves that thread.
  connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);

  connect(worker_, &EpisodeWorker::requestFinished, this, &EpisodeSession::finishRequest);
  connect(worker_, &EpisodeWorker::episodeClosed, this, [this] {
    adopt(makeRecordView(EpisodeRecord{}), Stage::Capture);
    setShown(false, false);
    Q_EMIT recordChanged(record(), next_);
  });
  connect(worker_, &EpisodeWorker::episodeStarted, this, [this](const SharedRecordView& v, Stage next) {
    adopt(v, next);
    setShown(true, false);
    Q_EMIT episodeStarted(record());
    Q_EMIT recordChanged(record(), next_);
  });
  connect(worker_, &EpisodeWorker::stageStarted, this, [this](Stage stage) {
    executing_ = stage == Stage::Execute;
    Q_EMIT stageStarted(stage);
  });
  connect(worker_, &EpisodeWorker::callWaiting, this, [this](int line, const QString& skill) {
    waiting_ = WaitingCall{line, skill};
    Q_EMIT callWaitingChanged(line, skill);
  });
  connect(worker_, &EpisodeWorker::stageFinished, this, [this](Stage stage, const SharedRecordView& v, Stage next) {
    if (stage == Stage::Execute) {
      executing_ = false;
      worker_->stepGate()->setStepping(false);
      clearWaiting();
    }
    adopt(v, next);
    Q_EMIT recordChanged(record(), next_);
    Q_EMIT stageFinished(stage, record());
    if (stage == Stage::Judge) Q_EMIT episodeFinished(record());
  });
  connect(worker_, &EpisodeWorker::recordEdited, this, [this](const SharedRecordView& v, Stage next) {
    adopt(v, next);
    Q_EMIT recordChanged(record(), next_);
  });
  connect(worker_, &EpisodeWorker::skillEvent, this, &EpisodeSession::skillEvent);
  connect(worker_, &EpisodeWorker::errorOccurred, this, &EpisodeSession::errorOccurred);
  connect(worker_, &EpisodeWorker::message, this, &EpisodeSession::message);
  connect(worker_, &EpisodeWorker::sceneChanged, this, &EpisodeSession::sceneChanged);
  // Runs on the new thread: the simulation, its camera and the policy sandbox yield to the GUI.
  connect(
      thread_, &QThread::started, thread_, [] { yieldToGuiThread(kBackgroundNice); }, Qt::DirectConnection);
  thread_->start();
}

EpisodeSession::~EpisodeSession() {
  worker_->requestStop();
  thread_->quit();
  thread_->wait();
}

template <class F>
void EpisodeSession::post(F&& call) {
  if (++pending_ == 1) {
    activity_->setBusy(SessionActivity::Work::Episode, true);
    Q_EMIT busyChanged(true);
  }
  // The worker is the context object: the call runs on its thread, in request order.
  QMetaObject::invokeMethod(worker_, std::forward<F>(call), Qt::QueuedConnection);
}

void EpisodeSession::finishRequest() {
  if (pending_ > 0 && --pending_ == 0) {
    activity_->setBusy(SessionActivity::Work::Episode, false);
    Q_EMIT busyChanged(false);
  }
}

// After adopt(): whoever follows the activity sees the new record and stage.
void EpisodeSession::setShown(bool hasEpisode, bool loaded) {
  hasEpisode_ = hasEpisode;
  loaded_ = loaded;
  activity_->setHasRecord(hasRecord());
}

void EpisodeSession::adopt(SharedRecordView view, Stage next) {
  view_ = view ? std::move(view) : makeRecordView(EpisodeRecord{});
  next_ = next;
}

void EpisodeSession::clearWaiting() {
  if (!waiting_) return;
  waiting_.reset();
  Q_EMIT callWaitingChanged(0, QString());
}

void EpisodeSession::freeRun() {
  worker_->stepGate()->setStepping(false);
  clearWaiting();
}

void EpisodeSession::runFreelyAfterConfirmation() {
  if (stepCalls_ || (confirmFirst_ && !motionConfirmed_))
    worker_->stepGate()->setStepping(true); // the next call waits; a call waiting already stays
  else
    freeRun();
}

void EpisodeSession::confirmMotion() {
  motionConfirmed_ = true;
  if (!waiting_) return;
  if (stepCalls_)
    step(); // that call goes; the next one waits
  else
    freeRun(); // lets the waiting call go and the rest run
}

void EpisodeSession::setStepCalls(bool on) {
  stepCalls_ = on;
  if (on && executing_) worker_->stepGate()->setStepping(true); // the running policy's next call waits
}

void EpisodeSession::emergencyStop(const QString& reason) {
  worker_->requestEmergencyStop(reason.toStdString());
  stop();
  post([w = worker_, reason] { w->recordStop(reason); });
}

void EpisodeSession::start(const QString& task, quint64 seed) {
  motionConfirmed_ = false;
  freeRun();
  post([w = worker_, task, seed] { w->start(task, seed); });
}

void EpisodeSession::step() {
  if (waiting_) {
    // The policy waits inside the running execute stage: the worker's queue is blocked
    // behind it, so the call is let go here, through the thread-safe gate. Stepping a call
    // is the operator's confirmation of it.
    motionConfirmed_ = true;
    waiting_.reset();
    worker_->stepGate()->step();
    Q_EMIT callWaitingChanged(0, QString());
    return;
  }
  if (busy()) return; // a step is taken only between stages or at a waiting call
  StepGate& gate = *worker_->stepGate();
  gate.reset();
  gate.setStepping(next_ == Stage::Execute);
  post([w = worker_] { w->step(); });
}

void EpisodeSession::runToEnd() {
  runFreelyAfterConfirmation();
  post([w = worker_] { w->runToEnd(); });
}

void EpisodeSession::setDescription(const QString& text) {
  post([w = worker_, text] { w->setDescription(text); });
}

void EpisodeSession::stop() {
  worker_->requestCancel(); // a waiting call sees it within the gate's 50 ms poll
  clearWaiting();
}

void EpisodeSession::pause() {
  worker_->requestPause();
  if (executing_) worker_->stepGate()->setStepping(true);
}

void EpisodeSession::setPolicyCode(const QString& code) {
  post([w = worker_, code] { w->setPolicyCode(code); });
}

} // namespace adarpg::widgets

namespace adarpg::widgets {

void EpisodeSession::rerun(const EpisodeConfig& config) {
  motionConfirmed_ = false;
  runFreelyAfterConfirmation();
  post([w = worker_, v = view_, config] { w->rerun(*v->record, config); });
}

void EpisodeSession::rerunFrom(Stage from) {
  if (!hasRecord()) {
    Q_EMIT errorOccurred(QStringLiteral("episode"), tr("there is no episode to re-run"));
    return;
  }
  try {
    rerun(rerunFromStage(record(), from, config_));
  } catch (const std::exception& e) {
    Q_EMIT errorOccurred(QStringLiteral("edit"), QString::fromUtf8(e.what()));
  }
}

void EpisodeSession::rerunWith(const EpisodeEdit& edit) {
  if (!hasRecord()) {
    Q_EMIT errorOccurred(QStringLiteral("episode"), tr("there is no episode to re-run"));
    return;
  }
  try {
    rerun(rerunConfig(record(), edit, config_));
  } catch (const std::exception& e) {
    Q_EMIT errorOccurred(QStringLiteral("edit"), QString::fromUtf8(e.what()));
  }
}

void EpisodeSession::reconfigure(const Backends& backends, const EpisodeConfig& config) {
  config_ = config;
  post([w = worker_, backends, config] { w->reconfigure(backends, config); });
}

void EpisodeSession::setBox(const Box& box) {
  post([w = worker_, box] { w->setBox(box); });
}

void EpisodeSession::showLoaded(const EpisodeRecord& record) {
  post([w = worker_] { w->close(); });
  adopt(makeRecordView(record), Stage::Done);
  setShown(false, true);
  Q_EMIT recordChanged(this->record(), next_);
}

} // namespace adarpg::widgets
