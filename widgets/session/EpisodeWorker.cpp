#include "widgets/session/EpisodeWorker.h"

#include <exception>

namespace adarpg::widgets {

void registerEpisodeMetaTypes() {
  qRegisterMetaType<adarpg::EpisodeRecord>("adarpg::EpisodeRecord");
  qRegisterMetaType<adarpg::SkillEvent>("adarpg::SkillEvent");
  qRegisterMetaType<adarpg::Stage>("adarpg::Stage");
  qRegisterMetaType<adarpg::SceneSnapshot>("adarpg::SceneSnapshot");
  qRegisterMetaType<adarpg::widgets::SharedRecordView>("adarpg::widgets::SharedRecordView");
}

EpisodeWorker::EpisodeWorker(EnvironmentFactory factory, Backends backends, EpisodeConfig config)
    : factory_(std::move(factory)), backends_(std::move(backends)), config_(std::move(config)) {
  registerEpisodeMetaTypes();
  // Called on this thread, inside the policy run, as a call starts to wait.
  gate_->setWaitingObserver([this](const SkillCall& c) { Q_EMIT callWaiting(c.line, QString::fromStdString(c.name)); });
}

EpisodeWorker::~EpisodeWorker() {
  // Explicit order: the episode holds a reference to the environment.
  episode_.reset();
  env_.reset();
}

void EpisodeWorker::start(const QString& task, quint64 seed) {
  beginRequest();
  EpisodeConfig cfg = config_;
  cfg.seed = seed;
  open(task, seed, std::move(cfg));
  Q_EMIT requestFinished();
}

void EpisodeWorker::rerun(const EpisodeRecord& record, const EpisodeConfig& config) {
  beginRequest();
  const QString task = QString::fromStdString(record.task);
  if (open(task, record.seed, config)) {
    Q_EMIT message(QStringLiteral("episode"), tr("re-running %1, seed %2 in a fresh scene").arg(task).arg(record.seed));
    runStages();
  }
  Q_EMIT requestFinished();
}

void EpisodeWorker::requestEmergencyStop(const std::string& reason) {
  {
    std::lock_guard<std::mutex> l(emergencyMutex_);
    emergencyReason_ = reason;
  }
  emergency_ = true;
  cancel_ = true;
}

void EpisodeWorker::recordStop(const QString& reason) {
  emergency_ = false; // a stop pressed between motions must not stop the next episode's first one
  if (episode_) {
    episode_->addSafetyEvent("stop: emergency stop (" + reason.toStdString() + ")");
    Q_EMIT recordEdited(shareRecord(), episode_->next());
  }
  Q_EMIT requestFinished();
}

void EpisodeWorker::close() {
  episode_.reset();
  env_.reset();
  Q_EMIT requestFinished();
}

bool EpisodeWorker::open(const QString& task, quint64 seed, EpisodeConfig cfg) {
  try {
    episode_.reset();
    env_.reset();
    // The view is told only once the new episode stands: a scene that cannot be built (a
    // record of an object file's task, a broken interpreter) must not wipe the record the
    // operator was looking at and editing.
    if (!factory_) throw std::runtime_error("no environment factory was given to the console");
    env_ = factory_(task.toStdString(), seed);
    if (!env_) throw std::runtime_error("the environment factory returned no scene");
    // A runner of this episode's own passes the gate: the configured one may be shared.
    Backends backends = backends_;
    if (backends.policy) {
      auto runner = std::make_shared<PolicyRunner>(*backends.policy);
      runner->setStepGate(gate_);
      backends.policy = std::move(runner);
    }
    episode_ = std::make_unique<Episode>(*env_, std::move(backends), std::move(cfg));
    episode_->setSkillObserver([this](const SkillEvent& e) {
      Q_EMIT skillEvent(e);
      publishScene(); // the pose each skill call ended in, however fast the simulation runs
    });
    episode_->setCancel([this] { return stopped(); });
    // Sampled between physics steps on this thread: a snapshot is a copy, so the GUI never
    // reads the world while it moves, and the simulation never waits for the GUI.
    sinceScene_.start();
    env_->addStepObserver([this] {
      // The arm is stepped here: an emergency stop reaches it at the next control tick.
      if (emergency_.exchange(false)) {
        std::lock_guard<std::mutex> l(emergencyMutex_);
        env_->arm().requestStop("emergency stop: " + emergencyReason_);
      }
      if (sinceScene_.elapsed() >= 1000 / kSceneRateHz) publishScene();
    });
    Q_EMIT episodeClosed();
    Q_EMIT episodeStarted(shareRecord(), episode_->next());
    publishScene();
    return true;
  } catch (const std::exception& e) {
    episode_.reset();
    env_.reset();
    Q_EMIT errorOccurred(QStringLiteral("episode"),
                         tr("could not start a %1 episode (seed %2): %3").arg(task).arg(seed).arg(e.what()));
    return false;
  }
}

void EpisodeWorker::publishScene() {
  sinceScene_.restart();
  if (!env_) return;
  SceneSnapshot snap = env_->sceneSnapshot();
  if (!snap.empty()) Q_EMIT sceneChanged(snap);
}

SharedRecordView EpisodeWorker::shareRecord() {
  lastView_ = makeRecordView(episode_->record(), lastView_.get());
  return lastView_;
}

bool EpisodeWorker::haveEpisode() {
  if (episode_) return true;
  Q_EMIT errorOccurred(QStringLiteral("episode"), tr("no episode is open; start a new episode first"));
  return false;
}

bool EpisodeWorker::runOneStage() {
  if (episode_->finished()) return false;
  const Stage stage = episode_->next();
  const EpisodeRecord& rec = episode_->record();
  const std::string errorBefore = rec.error, errorStageBefore = rec.errorStage;
  const std::size_t logBefore = rec.policyLog.size();
  Q_EMIT stageStarted(stage);
  try {
    episode_->step(); // records its own stage failures; anything escaping is reported here
  } catch (const std::exception& e) {
    Q_EMIT errorOccurred(QString::fromUtf8(toString(stage)), tr("unexpected failure: %1").arg(e.what()));
    Q_EMIT stageFinished(stage, shareRecord(), episode_->next());
    return false;
  }
  if (stage == Stage::Execute)
    for (std::size_t i = logBefore; i < rec.policyLog.size(); ++i)
      Q_EMIT message(QStringLiteral("policy"), QString::fromStdString(rec.policyLog[i]));
  if (!rec.error.empty() && (rec.error != errorBefore || rec.errorStage != errorStageBefore))
    Q_EMIT errorOccurred(QString::fromStdString(rec.errorStage), QString::fromStdString(rec.error));
  Q_EMIT stageFinished(stage, shareRecord(), episode_->next());
  publishScene();
  return !episode_->finished();
}

void EpisodeWorker::step() {
  beginRequest();
  if (haveEpisode()) {
    if (episode_->finished())
      Q_EMIT errorOccurred(QStringLiteral("episode"), tr("the episode has finished; start a new one"));
    else
      runOneStage();
  }
  Q_EMIT requestFinished();
}

void EpisodeWorker::runToEnd() {
  beginRequest();
  if (haveEpisode()) runStages();
  Q_EMIT requestFinished();
}

void EpisodeWorker::runStages() {
  while (!stopped() && !pause_ && runOneStage()) {}
  if (episode_ && !episode_->finished() && (cancel_ || pause_))
    Q_EMIT message(QStringLiteral("episode"), cancel_ ? tr("stopped by the operator") : tr("paused by the operator"));
}

void EpisodeWorker::setDescription(const QString& text) {
  if (haveEpisode()) {
    try {
      episode_->setDescription(text.toStdString());
      Q_EMIT message(QStringLiteral("edit"), tr("description replaced; the next step grounds it"));
      Q_EMIT recordEdited(shareRecord(), episode_->next());
    } catch (const std::exception& e) {
      Q_EMIT errorOccurred(QStringLiteral("edit"), QString::fromUtf8(e.what()));
    }
  }
  Q_EMIT requestFinished();
}

void EpisodeWorker::setPolicyCode(const QString& code) {
  if (haveEpisode()) {
    try {
      episode_->setPolicyCode(code.toStdString());
      Q_EMIT message(QStringLiteral("edit"), tr("policy code replaced; it runs at the execute stage"));
      Q_EMIT recordEdited(shareRecord(), episode_->next());
    } catch (const std::exception& e) {
      Q_EMIT errorOccurred(QStringLiteral("edit"), QString::fromUtf8(e.what()));
    }
  }
  Q_EMIT requestFinished();
}

} // namespace adarpg::widgets

namespace adarpg::widgets {

void EpisodeWorker::reconfigure(const Backends& backends, const EpisodeConfig& config) {
  backends_ = backends;
  config_ = config;
  Q_EMIT requestFinished();
}

void EpisodeWorker::setBox(const Box& box) {
  beginRequest();
  if (haveEpisode()) {
    bool replaced = false;
    try {
      episode_->setBox(box);
      replaced = true;
      Q_EMIT message(QStringLiteral("edit"), tr("box replaced by the operator's; segmenting it again"));
      Q_EMIT recordEdited(shareRecord(), episode_->next());
    } catch (const std::exception& e) {
      Q_EMIT errorOccurred(QStringLiteral("edit"), QString::fromUtf8(e.what()));
    }
    if (replaced) runOneStage(); // the segment stage, from the new box
  }
  Q_EMIT requestFinished();
}

} // namespace adarpg::widgets
