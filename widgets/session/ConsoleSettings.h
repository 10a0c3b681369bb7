#pragma once
/// The console's backend choice and skill parameters as stored in QSettings (SettingsKeys.h),
/// with the built-in defaults for keys never written. The API key is not among them.
#include "core/episode/BackendFactory.h"

#include <QStringList>

class QSettings;

namespace adarpg::widgets {

/// Backends, endpoints and files from `s`; BackendChoice's defaults where a key is absent.
BackendChoice backendChoiceFrom(const QSettings& s);
/// Thresholds and step sizes from `s` over `params` (kept where a key is absent).
SkillParams skillParamsFrom(const QSettings& s, SkillParams params = {});
/// Writes `choice` and the thresholds and step sizes of `params` to `s`.
void store(QSettings& s, const BackendChoice& choice, const SkillParams& params);

/// One line per model file of `choice` that is named but cannot be read ("SAM encoder file
/// /x/sam_enc.pt does not exist"), for the log. Files the chosen grounder and variant do not
/// use are checked too: the choice is kept for later, and the operator hears about it now.
QStringList unreadableModelFiles(const BackendChoice& choice);

} // namespace adarpg::widgets
