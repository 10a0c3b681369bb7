#pragma once
/// `adarpg perceive`: the episode's perception stages on a captured frame folder. Argument
/// parsing and wiring only.
#include <QStringList>

namespace adarpg::cli {

int runPerceive(const QStringList& args);

} // namespace adarpg::cli
