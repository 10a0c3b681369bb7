#pragma once
/// A user action of the console beyond wiring: its QAction, when it may act, and what it does.
/// The "may act now" state comes from the session's activity (SessionActivity.h), so each
/// reaction only says which work holds it back; the action is enabled and disabled as that
/// work starts and ends, and a trigger while it may not act does nothing.
#include <QObject>

class QAction;
class QKeySequence;
class QWidget;

namespace adarpg::widgets {

class SessionActivity;

class Reaction : public QObject {
  Q_OBJECT
public:
  /// The action (the first, for a reaction with more).
  QAction* action() const { return action_; }
  /// Sets the actions' texts in the current language.
  virtual void retranslate() = 0;
  /// Enables the actions as mayAct() allows now; called whenever the activity changes.
  virtual void updateState();

protected:
  /// An action named `objectName` with `shortcut`, parented to `dialogParent`, which also
  /// parents the reaction's dialogs. `activity`: what the action waits for; null for one that
  /// never waits. Subclasses call retranslate() and updateState() once they are built.
  Reaction(const char* objectName, const QKeySequence& shortcut, QWidget* dialogParent, const SessionActivity* activity);

  /// What a trigger of action() does while mayAct().
  virtual void act() = 0;
  /// Whether action() may act now; by default, while nothing holds it back.
  virtual bool mayAct() const { return true; }

  /// A further action of this reaction (e.g. Save beside Open).
  QAction* addAction(const char* objectName, const QKeySequence& shortcut);
  QWidget* dialogParent() const { return dialogParent_; }
  /// The activity given at construction (never null in a reaction that was given one).
  const SessionActivity& activity() const { return *activity_; }

private:
  QWidget* dialogParent_ = nullptr;
  const SessionActivity* activity_ = nullptr;
  QAction* action_ = nullptr;
};

} // namespace adarpg::widgets
