#pragma once
// Applies settings through the console's SettingsReaction and waits for the backends, which it
// makes off the GUI thread: true when they were made and handed to the session.
#include "widgets/reactions/SettingsReaction.h"

#include <QSignalSpy>

inline bool applyAndWait(adarpg::widgets::SettingsReaction& reaction, const adarpg::BackendChoice& choice,
                         const adarpg::SkillParams& params, int timeoutMs = 120000) {
  QSignalSpy done(&reaction, &adarpg::widgets::SettingsReaction::finished);
  if (!reaction.apply(choice, params)) return false;
  if (!done.wait(timeoutMs)) return false;
  return done.first().first().toBool();
}
