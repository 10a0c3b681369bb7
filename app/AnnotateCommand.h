#pragma once
/// `adarpg affordance annotate` and `adarpg affordance dataset list|check`: a part annotated
/// from a cloud file or a URDF link, a box and a surface, headless; a part set listed and
/// checked entry by entry.
#include <QStringList>

namespace adarpg::cli {

int runAffordanceAnnotate(const QStringList& args);
int runAffordanceDataset(const QStringList& args);

} // namespace adarpg::cli
