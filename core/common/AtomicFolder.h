#pragma once
/// Writing a folder so that a reader sees the old one or the new one, never half of either:
/// the contents go to a temporary sibling, which then takes the folder's place.
#include <QDir>
#include <QStringList>
#include <functional>
#include <string>

namespace adarpg {

/// Writes the folder `dirPath` through `write` (given the temporary folder). An existing folder
/// is replaced only when it is empty, or when it holds `ownNames.front()` (a marker file only
/// such folders have) and nothing but top-level entries matching `ownNames` (wildcards
/// allowed): a folder of someone else's, or one a user added files to at its top, is never
/// deleted (what is inside a matching subfolder is not looked at). A path that is a
/// file is refused. Errors are adarpg::Error(stage, ...), and on any error the old folder
/// stays as it was. The temporary sibling is named after this process, and one left by a writer
/// that was killed (its process gone) is removed by the next write to the same folder.
void replaceFolder(const std::string& dirPath, const QStringList& ownNames, const std::string& stage,
                   const std::function<void(const QDir&)>& write);

} // namespace adarpg
