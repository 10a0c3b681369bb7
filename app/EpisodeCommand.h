#pragma once
/// `adarpg episode` and `adarpg policy check`: argument parsing and wiring only.
#include <QStringList>

namespace adarpg::cli {

int runEpisode(const QStringList& args);
int runPolicyCheck(const QStringList& args);

} // namespace adarpg::cli
