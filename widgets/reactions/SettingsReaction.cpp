#include "widgets/reactions/SettingsReaction.h"
#include "widgets/session/SettingsKeys.h"

#include "widgets/session/ConsoleSettings.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/session/SessionActivity.h"
#include "widgets/dialogs/SettingsDialog.h"
#include "core/common/Error.h"
#include "core/episode/BackendFactory.h"

#include <QAction>
#include <QFutureWatcher>
#include <QSettings>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>
#include <optional>

namespace adarpg::widgets {
namespace {

/// The outcome of making the backends on the pool thread.
struct Made {
  std::optional<Backends> backends;
  QString stage; ///< of an adarpg::Error; empty for another exception
  QString error;
};

} // namespace

SettingsReaction::SettingsReaction(EpisodeSession& session, QWidget* dialogParent, BackendMaker make)
    : Reaction("actionSettings", QKeySequence(Qt::CTRL | Qt::Key_Comma), // Preferences is empty on some platforms
               dialogParent, &session.activity()),
      session_(session), make_(std::move(make)) {
  retranslate();
  updateState();
}

void SettingsReaction::act() {
  SettingsDialog dialog(dialogParent());
  QSettings s;
  dialog.setValues(backendChoiceFrom(s), skillParamsFrom(s, session_.config().skills));
  dialog.setRobotUrl(s.value(settings::kRobotUrl).toString());
  if (dialog.exec() != QDialog::Accepted) return;
  applyRobotUrl(dialog.robotUrl());
  apply(dialog.choice(), dialog.params(session_.config().skills));
}

void SettingsReaction::retranslate() { action()->setText(tr("S&ettings…")); }

bool SettingsReaction::busy() const { return activity().busy(SessionActivity::Work::Backends); }

void SettingsReaction::setBusy(bool busy) {
  // The activity enables the actions that wait for the backends, this one among them.
  session_.activity().setBusy(SessionActivity::Work::Backends, busy);
  Q_EMIT busyChanged(busy);
}

void SettingsReaction::applyRobotUrl(const QString& url) {
  QSettings s;
  if (s.value(settings::kRobotUrl).toString() == url) return;
  s.setValue(settings::kRobotUrl, url);
  Q_EMIT robotUrlChanged(url);
}

bool SettingsReaction::apply(const BackendChoice& choice, const SkillParams& params, std::function<void(bool)> then) {
  if (busy()) return false;
  QSettings s;
  store(s, choice, params); // kept even when a backend fails: the operator's choice stands
  return adopt(choice, params, std::move(then));
}

bool SettingsReaction::applyAffordanceWeights(const QString& weights) {
  const QSettings s;
  BackendChoice choice = backendChoiceFrom(s);
  choice.affordanceWeights = weights.toStdString();
  return apply(choice, skillParamsFrom(s, session_.config().skills));
}

bool SettingsReaction::adopt(const BackendChoice& choice, const SkillParams& params, std::function<void(bool)> then) {
  if (busy()) return false;
  // A named model file that is missing is said at once, whether or not these backends use it.
  for (const QString& problem : unreadableModelFiles(choice))
    Q_EMIT errorOccurred(QStringLiteral("settings"), tr("%1; the setting is kept").arg(problem));
  setBusy(true);
  auto* watcher = new QFutureWatcher<Made>(this);
  connect(watcher, &QFutureWatcher<Made>::finished, this,
          [this, watcher, variant = choice.variant, params, then = std::move(then)] {
            const Made made = watcher->result();
            watcher->deleteLater();
            setBusy(false);
            const bool ok = made.backends.has_value();
            if (ok) {
              EpisodeConfig config = session_.config();
              config.skills = params;
              config.variant = variant;
              session_.reconfigure(*made.backends, config);
              Q_EMIT applied(*made.backends, config);
            } else if (!made.stage.isEmpty()) {
              Q_EMIT errorOccurred(QStringLiteral("settings"),
                                   tr("%1: %2; new episodes keep the backends they had").arg(made.stage, made.error));
            } else {
              Q_EMIT errorOccurred(QStringLiteral("settings"),
                                   tr("%1; new episodes keep the backends they had").arg(made.error));
            }
            Q_EMIT finished(ok);
            if (then) then(ok);
          });
  watcher->setFuture(QtConcurrent::run([make = make_, choice] {
    Made m;
    try {
      m.backends = make(choice);
    } catch (const Error& e) {
      m.stage = QString::fromStdString(e.stage());
      m.error = QString::fromUtf8(e.what());
    } catch (const std::exception& e) { // what a library let through (libtorch, nlohmann)
      m.error = QString::fromUtf8(e.what());
    } catch (...) {
      m.error = QStringLiteral("the backends failed with an exception that says nothing");
    }
    return m;
  }));
  return true;
}

} // namespace adarpg::widgets
