#include "SettingsReaction.h"

#include "ConsoleSettings.h"
#include "EpisodeSession.h"
#include "SettingsDialog.h"
#include "common/Error.h"

#include <QAction>
#include <QSettings>

#include <exception>

namespace adarpg::widgets {

SettingsReaction::SettingsReaction(EpisodeSession& session, QWidget* dialogParent)
    : QObject(dialogParent), session_(session), dialogParent_(dialogParent) {
  action_ = new QAction(this);
  action_->setObjectName(QStringLiteral("actionSettings"));
  action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma)); // Preferences is empty on some platforms
  connect(action_, &QAction::triggered, this, [this] {
    SettingsDialog dialog(dialogParent_);
    QSettings s;
    dialog.setValues(backendChoiceFrom(s), skillParamsFrom(s, session_.config().skills));
    if (dialog.exec() == QDialog::Accepted) apply(dialog.choice(), dialog.params(session_.config().skills));
  });
  retranslate();
}

void SettingsReaction::retranslate() { action_->setText(tr("S&ettings…")); }

bool SettingsReaction::apply(const BackendChoice& choice, const SkillParams& params) {
  QSettings s;
  store(s, choice, params); // kept even when a backend fails: the operator's choice stands
  // A named model file that is missing is said at once, whether or not these backends use it.
  for (const QString& problem : unreadableModelFiles(choice))
    Q_EMIT errorOccurred(QStringLiteral("settings"), tr("%1; the setting is kept").arg(problem));
  EpisodeConfig config = session_.config();
  config.skills = params;
  Backends backends;
  try {
    backends = makeBackends(choice);
  } catch (const Error& e) {
    Q_EMIT errorOccurred(QStringLiteral("settings"),
                         tr("%1: %2; new episodes keep the backends they had").arg(QString::fromStdString(e.stage()),
                                                                                  QString::fromUtf8(e.what())));
    return false;
  } catch (const std::exception& e) {
    Q_EMIT errorOccurred(QStringLiteral("settings"),
                         tr("%1; new episodes keep the backends they had").arg(QString::fromUtf8(e.what())));
    return false;
  }
  config.variant = choice.variant;
  session_.reconfigure(backends, config);
  Q_EMIT applied(backends, config);
  return true;
}

} // namespace adarpg::widgets
