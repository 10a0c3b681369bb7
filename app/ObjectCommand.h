#pragma once
/// `adarpg object check FILE`: builds an object file (declarative, or a sidecar naming a
/// URDF) and shows its parts and joints, or names the field that is wrong.
/// `adarpg object export`: writes a task's object for a seed as a PartNet-Mobility-style
/// folder (mobility.urdf, OBJ meshes, adarpg.json sidecar).
#include <QStringList>

namespace adarpg::cli {

int runObjectCheck(const QStringList& args);
int runObjectExport(const QStringList& args);

} // namespace adarpg::cli
