#pragma once
/// `adarpg episode`, `adarpg policy check` and `adarpg policy bench`: argument parsing and
/// wiring only.
#include <QStringList>

namespace adarpg::cli {

int runEpisode(const QStringList& args);
int runPolicyCheck(const QStringList& args);
int runPolicyBench(const QStringList& args);

} // namespace adarpg::cli
