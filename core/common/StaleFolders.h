#pragma once
/// Temporary folders named after the process that made them, so that one left behind by a
/// process that was killed (SIGKILL runs no clean-up) can be told from one still in use and
/// removed by the next process that looks.
#include <QString>

namespace adarpg {

/// `prefix` followed by this process's id and a dash: the start of a QTemporaryDir template,
/// e.g. "/tmp/adarpg-sandbox-" -> "/tmp/adarpg-sandbox-4242-".
QString ownedPrefix(const QString& prefix);

/// Removes every folder in `dir` whose name is `namePrefix`, a process id, a dash and more,
/// when that process no longer runs and the folder belongs to this user; returns how many.
/// Folders of running processes, of other users and of other names are left alone.
int removeStaleFolders(const QString& dir, const QString& namePrefix);

} // namespace adarpg
