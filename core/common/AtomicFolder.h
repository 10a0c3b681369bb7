#pragma once
/// Writing a folder so that a reader sees the old one or the new one, never half of either:
/// the contents go to a temporary sibling, which then takes the folder's place.
#include <QDir>
#include <functional>
#include <string>

namespace adarpg {

/// Writes the folder `dirPath` through `write` (given the temporary folder). An existing folder
/// is replaced only when it is empty or holds `marker` (a file only such folders have); errors
/// are adarpg::Error(stage, ...), and on any error the old folder stays as it was.
void replaceFolder(const std::string& dirPath, const std::string& marker, const std::string& stage,
                   const std::function<void(const QDir&)>& write);

} // namespace adarpg
