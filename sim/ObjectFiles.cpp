#include "sim/ObjectFiles.h"
#include "core/common/Error.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/objects/ObjectExport.h"
#include "sim/SimScene.h"
#include "sim/arm/SimArm.h"
#include "sim/objects/ArticulatedObject.h"
#include "sim/physics/World.h"
#include "sim/render/Visuals.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <QDir>
#include <algorithm>

namespace adarpg::sim {

namespace {

// The smallest move of a point (along x and up) after which the arm reaches it against
// `normal`; zero where none of the moves tried does.
Eigen::Vector3d smallestReachingMove(SimArm& arm, const Eigen::Vector3d& at, const Eigen::Vector3d& normal) {
  std::vector<Eigen::Vector3d> moves;
  for (int x = -3; x <= 3; ++x)
    for (int z = 0; z <= 4; ++z)
      if (x != 0 || z != 0) moves.emplace_back(0.05 * x, 0, 0.05 * z);
  std::stable_sort(moves.begin(), moves.end(), [](const auto& a, const auto& b) { return a.norm() < b.norm(); });
  for (const Eigen::Vector3d& m : moves)
    if (arm.reachesAgainst(at + m, normal)) return m;
  return Eigen::Vector3d::Zero();
}

} // namespace

ObjectSummary inspectObjectFile(const std::string& path, std::uint64_t seed) {
  SceneOptions options;
  options.objectFile = path;
  SimScene scene("", seed, options);
  ArticulatedObject& object = scene.object();
  ObjectSummary s;
  s.task = object.task();
  s.instruction = object.instruction();
  s.mechanism = object.mechanismSummary();
  const Body& body = scene.world().body(object.task());
  for (const auto& [link, index] : body.linkIndex) {
    for (const std::int32_t id : body.visualIdsOf(index)) {
      if (id < 0) continue;
      const Eigen::Isometry3d T = scene.world().visualPose(id);
      for (const auto& shape : scene.world().visuals()[std::size_t(id)].shapes) {
        const Eigen::AlignedBox3d b = boundsInLink(shape);
        for (int k = 0; k < 8; ++k) s.worldBounds.extend(T * b.corner(Eigen::AlignedBox3d::CornerType(k)));
      }
    }
  }
  std::vector<std::pair<int, std::string>> byIndex;
  for (const auto& [link, index] : body.linkIndex) byIndex.emplace_back(index, link);
  std::sort(byIndex.begin(), byIndex.end());
  for (const auto& [index, link] : byIndex)
    s.masses.emplace_back(link, index < 0 ? body.mb->getBaseMass() : body.mb->getLinkMass(index));
  const Frame frame = scene.camera().capture();
  auto& arm = static_cast<SimArm&>(scene.arm());
  for (const auto& part : object.parts()) {
    const PartGeometry g = object.partGeometry(part.link);
    ObjectSummary::Part p{part.link, part.kind, part.surface, g.localBox.sizes()};
    p.surfaceNormal = g.worldNormal();
    p.surfaceCentre = g.T_world_link * (g.localBox.center() + g.surfaceNormal.cwiseProduct(g.localBox.sizes() / 2));
    p.pixels = partPixels(frame, object.task(), part);
    p.reachable = arm.reachesAgainst(p.surfaceCentre, p.surfaceNormal);
    if (!p.reachable) p.reachableIfMoved = smallestReachingMove(arm, p.surfaceCentre, p.surfaceNormal);
    s.parts.push_back(p);
  }
  s.successAtRest = object.judge().success;
  s.warnings = meshWarnings(scene.world().visuals());
  return s;
}

std::string exportTaskObject(const std::string& task, std::uint64_t seed, const std::string& dir) {
  const std::string description = embeddedObjectFile(task);
  if (description.empty()) throw Error("object", "task '" + task + "' has no embedded object file");
  const std::string source = ":/objects/" + task + ".json";
  World world;
  DeclaredObject object(world, description, source, seed);
  exportObject(object, description, source, seed, dir);
  return QDir(QString::fromStdString(dir)).filePath("adarpg.json").toStdString();
}

} // namespace adarpg::sim
