#pragma once
/// `adarpg sim-check`: how often a policy opens a task's object over seeded episodes with
/// oracle perception, to show that the mechanisms are solvable and that they matter.
#include <QStringList>

namespace adarpg::cli {

int runSimCheck(const QStringList& args);

} // namespace adarpg::cli
