#pragma once
// A PartNet-Mobility-style cabinet folder (URDF, OBJ meshes, sidecar) written by the tests of
// external objects.
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <sstream>
#include <string>

namespace adarpg::test {

inline void write(const QString& path, const std::string& text) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
  f.write(text.data(), qint64(text.size()));
}

/// An axis-aligned box as OBJ text with quad faces (the reader must triangulate them).
inline std::string boxObj(double x, double y, double z) {
  std::ostringstream o;
  o << "# box\n";
  for (int k = 0; k < 8; ++k)
    o << "v " << ((k & 1) ? x / 2 : -x / 2) << ' ' << ((k & 2) ? y / 2 : -y / 2) << ' ' << ((k & 4) ? z / 2 : -z / 2)
      << "\n";
  o << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return o.str();
}

/// A cabinet with a drawer and its handle as PartNet-Mobility writes them: y up (the base's
/// fixed joint turns it z up), meshes under textured_objs/, one through package://, no
/// inertial elements. Sizes are in the model's units; the sidecar scales them by 0.5.
inline std::string cabinetUrdf(const std::string& handleMesh = "package://partnet/textured_objs/handle.obj",
                               const std::string& limits = "lower=\"0\" upper=\"0.4\"") {
  return R"(<?xml version="1.0"?>
<robot name="partnet_cabinet">
 <link name="base"/>
 <link name="link_0">
  <visual><origin xyz="0 0.3 0"/><geometry><mesh filename="textured_objs/body.obj"/></geometry></visual>
  <collision><origin xyz="0 0.3 0"/><geometry><mesh filename="textured_objs/body.obj"/></geometry></collision>
 </link>
 <joint name="joint_fixed" type="fixed"><origin rpy="1.570796326794897 0 -1.570796326794897" xyz="0 0 0"/>
  <parent link="base"/><child link="link_0"/></joint>
 <link name="link_1">
  <visual><origin xyz="0 0 0"/><geometry><mesh filename="textured_objs/drawer.obj"/></geometry></visual>
  <collision><origin xyz="0 0 0"/><geometry><mesh filename="textured_objs/drawer.obj"/></geometry></collision>
 </link>
 <joint name="joint_0" type="prismatic"><origin xyz="0 0.3 0.42"/><axis xyz="0 0 1"/>
  <parent link="link_0"/><child link="link_1"/><limit )" +
         limits + R"(/></joint>
 <link name="link_2">
  <visual><origin xyz="0 0 0"/><geometry><mesh filename=")" +
         handleMesh + R"("/></geometry></visual>
  <collision><origin xyz="0 0 0"/><geometry><mesh filename=")" +
         handleMesh + R"("/></geometry></collision>
 </link>
 <joint name="joint_1" type="fixed"><origin xyz="0 0 0.04"/><parent link="link_1"/><child link="link_2"/></joint>
</robot>
)";
}

inline std::string cabinetSidecar(const std::string& extra = "") {
  return R"J({
  "task": "cabinet", "instruction": "open the drawer",
  "urdf": "mobility.urdf", "scale": 0.5, )J" +
         extra + R"J(
  "pose": {"xyz": [0.75, 0, 0], "yaw": 0}, "look_at": [-0.1, 0, 0.2], "camera": [-0.45, 0.1, 0.3],
  "state": {"locked": 1},
  "parts": [{"link": "link_2", "kind": "handle", "surface": "+z"}],
  "mechanism": [{"type": "lock", "joint": "joint_0", "while": "locked == 1"}],
  "success": {"when": "joint_0 > 0.05", "value": "joint_0", "threshold": 0.05, "quantity": "drawer travel (m)"}
})J";
}

/// Writes the cabinet folder into `dir` and returns the sidecar's path.
inline std::string writeCabinet(const QDir& dir, const std::string& urdf = cabinetUrdf(),
                                const std::string& sidecar = cabinetSidecar()) {
  write(dir.filePath("textured_objs/body.obj"), boxObj(0.8, 0.6, 0.8));
  write(dir.filePath("textured_objs/drawer.obj"), boxObj(0.7, 0.2, 0.05));
  write(dir.filePath("textured_objs/handle.obj"), boxObj(0.24, 0.04, 0.06));
  write(dir.filePath("textured_objs/handle.dae"), "<COLLADA/>");
  write(dir.filePath("mobility.urdf"), urdf);
  write(dir.filePath("adarpg.json"), sidecar);
  return dir.filePath("adarpg.json").toStdString();
}

/// A box-built cabinet (z up, 0.3 x 0.4 x 0.3 m) with a door hinged along its lower front edge,
/// `hingeHeight` above the cabinet's bottom, opening toward -x down to -1.5 rad; no meshes.
inline std::string dropDoorCabinetUrdf(double hingeHeight) {
  return R"(<?xml version="1.0"?>
<robot name="low_cabinet">
 <link name="body">
  <visual><origin xyz="0 0 0.15"/><geometry><box size="0.3 0.4 0.3"/></geometry></visual>
  <collision><origin xyz="0 0 0.15"/><geometry><box size="0.3 0.4 0.3"/></geometry></collision>
 </link>
 <link name="door">
  <visual><origin xyz="-0.01 0 0.13"/><geometry><box size="0.02 0.36 0.26"/></geometry></visual>
  <collision><origin xyz="-0.01 0 0.13"/><geometry><box size="0.02 0.36 0.26"/></geometry></collision>
 </link>
 <joint name="hinge" type="revolute"><origin xyz="-0.15 0 )" +
         std::to_string(hingeHeight) + R"("/><axis xyz="0 1 0"/>
  <parent link="body"/><child link="door"/><limit lower="-1.5" upper="0"/></joint>
</robot>
)";
}

/// Its sidecar (URDF cabinet.urdf), standing at `xyz` ("x, y, z").
inline std::string dropDoorCabinetSidecar(const std::string& xyz) {
  return R"J({"task": "low_cabinet", "instruction": "open the door", "urdf": "cabinet.urdf",
  "pose": {"xyz": [)J" +
         xyz + R"J(]}, "parts": [{"link": "door", "kind": "handle", "surface": "-x"}],
  "success": {"when": "hinge < -0.4", "value": "-hinge", "threshold": 0.4, "quantity": "door swing (rad)"}})J";
}

/// A low box-built chest (z up, 0.3 x 0.4 x 0.1 m) with one drawer pulled toward -x by a
/// handle on its front, `handle` its box size ("x y z", metres), centred 4 cm above the table.
inline std::string lowDrawerUrdf(const std::string& handle) {
  return R"(<?xml version="1.0"?>
<robot name="low_chest">
 <link name="body">
  <visual><origin xyz="0 0 0.05"/><geometry><box size="0.3 0.4 0.1"/></geometry></visual>
  <collision><origin xyz="0 0 0.05"/><geometry><box size="0.3 0.4 0.1"/></geometry></collision>
 </link>
 <link name="handle">
  <visual><geometry><box size=")" +
         handle + R"("/></geometry></visual>
  <collision><geometry><box size=")" +
         handle + R"("/></geometry></collision>
 </link>
 <joint name="slide" type="prismatic"><origin xyz="-0.16 0 0.04"/><axis xyz="-1 0 0"/>
  <parent link="body"/><child link="handle"/><limit lower="0" upper="0.2"/></joint>
</robot>
)";
}

/// Its sidecar (URDF chest.urdf), standing at `xyz` ("x, y, z").
inline std::string lowDrawerSidecar(const std::string& xyz) {
  return R"J({"task": "low_chest", "instruction": "open the drawer", "urdf": "chest.urdf",
  "pose": {"xyz": [)J" +
         xyz + R"J(]}, "parts": [{"link": "handle", "kind": "handle", "surface": "-x"}],
  "success": {"when": "slide > 0.05", "value": "slide", "threshold": 0.05, "quantity": "drawer travel (m)"}})J";
}

} // namespace adarpg::test
