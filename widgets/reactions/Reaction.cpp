#include "widgets/reactions/Reaction.h"

#include "widgets/session/SessionActivity.h"

#include <QAction>
#include <QKeySequence>
#include <QWidget>

namespace adarpg::widgets {

Reaction::Reaction(const char* objectName, const QKeySequence& shortcut, QWidget* dialogParent,
                   const SessionActivity* activity)
    : QObject(dialogParent), dialogParent_(dialogParent), activity_(activity) {
  action_ = addAction(objectName, shortcut);
  connect(action_, &QAction::triggered, this, [this] {
    if (mayAct()) act();
  });
  if (activity_) connect(activity_, &SessionActivity::changed, this, &Reaction::updateState);
}

QAction* Reaction::addAction(const char* objectName, const QKeySequence& shortcut) {
  auto* a = new QAction(this);
  a->setObjectName(QString::fromLatin1(objectName));
  a->setShortcut(shortcut);
  return a;
}

void Reaction::updateState() { action_->setEnabled(mayAct()); }

} // namespace adarpg::widgets
