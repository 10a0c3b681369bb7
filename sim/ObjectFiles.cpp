#include "sim/ObjectFiles.h"
#include "core/common/Error.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/objects/ObjectExport.h"
#include "sim/SimScene.h"
#include "sim/arm/SimArm.h"
#include "sim/objects/ArticulatedObject.h"
#include "sim/physics/World.h"
#include "core/skills/GraspGeometry.h"
#include "core/skills/SkillParams.h"
#include "sim/render/Visuals.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <QDir>
#include <algorithm>

namespace adarpg::sim {

namespace {

// The approaches a grasp tries on a face (PrimitiveSkills): against it, then tilted by the
// skills' bar tilt up, down and to either side.
std::vector<Eigen::Vector3d> approachNormals(const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d
      side = (std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).cross(n).normalized();
  const Eigen::Vector3d up = n.cross(side);
  const double t = SkillParams{}.barTilt;
  return {n, Eigen::AngleAxisd(t, side) * n, Eigen::AngleAxisd(-t, side) * n, Eigen::AngleAxisd(t, up) * n,
          Eigen::AngleAxisd(-t, up) * n};
}

// The first of approachNormals() along which the arm reaches `at` (0: straight), or -1.
int reachingApproach(SimArm& arm, const Eigen::Vector3d& at, const Eigen::Vector3d& normal) {
  const std::vector<Eigen::Vector3d> normals = approachNormals(normal);
  for (std::size_t k = 0; k < normals.size(); ++k)
    if (arm.reachesAgainst(at, normals[k])) return int(k);
  return -1;
}

// The smallest move of a point (along x and up) after which the arm reaches it against
// `normal`, straight: each failing test costs the IK's restarts, and five approaches for every
// move would make the check of an unreachable part take a minute. Zero where none of the moves
// tried does.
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

// handClearance of ObjectSummary::Part: the tool at `at` against `normal`, its fingers closing
// as a grasp closes on the part's box `size` (link frame `R`): across its narrow side seen along
// the approach (narrowSide()), or any way for a box not twice as long as wide.
double handClearance(const Eigen::Vector3d& at, const Eigen::Vector3d& normal, const Eigen::Matrix3d& R,
                     const Eigen::Vector3d& size) {
  const Eigen::Vector3d z = -normal.normalized();
  // A uniform box's spread: its size squared over 12 along each of its axes.
  const Eigen::Matrix3d spread = R * (size.array().square() / 12.0).matrix().asDiagonal() * R.transpose();
  std::vector<Eigen::Vector3d> closing;
  if (const auto narrow = narrowSide(spread, z, z.unitOrthogonal()))
    closing.push_back(*narrow);
  else
    for (int step = 0; step < 12; ++step) // a round part: the fingers may close any way
      closing.push_back(Eigen::AngleAxisd(step * M_PI / 12, z) * z.unitOrthogonal());
  double best = -1e9;
  for (const Eigen::Vector3d& y : closing) {
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.linear().col(0) = y.cross(z);
    tool.linear().col(1) = y;
    tool.linear().col(2) = z;
    tool.translation() = at;
    best = std::max(best, SimArm::handBoxAt(tool).min().z());
  }
  return best;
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
  if (const auto* declared = dynamic_cast<const DeclaredObject*>(&object)) s.standsUp = declared->standsUp();
  Body& body = scene.world().body(object.task());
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
    ObjectSummary::Part p;
    p.link = part.link;
    p.kind = part.kind;
    p.surface = part.surface;
    p.size = g.localBox.sizes();
    p.surfaceNormal = g.worldNormal();
    p.surfaceCentre = g.T_world_link * (g.localBox.center() + g.surfaceNormal.cwiseProduct(g.localBox.sizes() / 2));
    p.pixels = partPixels(frame, object.task(), part);
    const int approach = reachingApproach(arm, p.surfaceCentre, p.surfaceNormal);
    p.reachable = approach >= 0;
    p.reachedTilted = approach > 0;
    if (!p.reachable) p.reachableIfMoved = smallestReachingMove(arm, p.surfaceCentre, p.surfaceNormal);
    p.handClearance = handClearance(p.surfaceCentre, p.surfaceNormal, g.T_world_link.linear(), p.size);
    if (const auto* declared = dynamic_cast<const DeclaredObject*>(&object)) {
      const DeclaredObject::PartJoint j = declared->partJoint(part.link);
      p.joint = j.joint;
      p.lower = j.lower;
      p.upper = j.upper;
      p.start = j.start;
      if (!j.joint.empty() && j.type != "continuous") // a free-turning joint turns about itself
        p.sweep = sweepJoint(scene.world(), body, body.joint(j.joint), j.lower, j.upper, j.start, j.type == "revolute");
    }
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
