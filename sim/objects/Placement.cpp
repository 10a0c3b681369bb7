#include "sim/objects/Placement.h"
#include "sim/physics/UrdfGeometry.h"
#include "sim/physics/UrdfPose.h"

#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace adarpg::sim {
namespace {

constexpr double kGravity = 9.81;

Eigen::Vector3d axisOf(const urdf::Joint& j) { return {j.axis.x, j.axis.y, j.axis.z}; }

/// Pose of the joint's motion at position q (about or along its axis, in the joint frame).
Eigen::Isometry3d motion(const urdf::Joint& j, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d a = axisOf(j).normalized();
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS)
    m.linear() = Eigen::AngleAxisd(q, a).toRotationMatrix();
  else if (j.type == urdf::Joint::PRISMATIC)
    m.translation() = q * a;
  return m;
}

} // namespace

Eigen::Matrix3d readOrientation(const ObjectReader& rd, const Json& pose) {
  Eigen::Matrix3d up = Eigen::Matrix3d::Identity();
  if (pose.contains("up")) {
    const std::string name = rd.str(pose, "up", "pose");
    const Eigen::Vector3d axis = surfaceAxis(name);
    if (axis.isZero()) rd.fail("pose.up", "'" + name + "' is not one of +x, -x, +y, -y, +z, -z");
    // The shortest turn taking that axis to +z; half a turn about x for -z.
    up = axis.z() < -0.5 ? Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                         : Eigen::Quaterniond::FromTwoVectors(axis, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  const Eigen::Vector3d rpy = rd.vec3(pose, "rpy", "pose", Eigen::Vector3d::Zero());
  const Eigen::Matrix3d fixedAxes = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                        .toRotationMatrix();
  const double yaw = rd.num(pose, "yaw", "pose", 0.0);
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * fixedAxes * up;
}

std::map<std::string, Eigen::Isometry3d> linkPosesAtStart(const urdf::ModelInterface& model,
                                                          const std::vector<LinkSpec>& links) {
  std::map<std::string, double> start;
  for (const auto& l : links)
    if (l.movable()) start[l.joint] = l.start;
  std::map<std::string, Eigen::Isometry3d> poses;
  std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&)> visit =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& T) {
        poses[link->name] = T;
        for (const auto& c : link->child_links) {
          const auto& j = *c->parent_joint;
          const auto q = start.find(j.name);
          visit(c, T * toEigen(j.parent_to_joint_origin_transform) * motion(j, q == start.end() ? 0.0 : q->second));
        }
      };
  if (model.getRoot()) visit(model.getRoot(), Eigen::Isometry3d::Identity());
  return poses;
}

Eigen::AlignedBox3d modelBounds(const urdf::ModelInterface& model, const std::string& meshDir,
                                const std::map<std::string, Eigen::Isometry3d>& poses, const Eigen::Isometry3d& frame,
                                const std::set<std::string>* only) {
  Eigen::AlignedBox3d box;
  for (const auto& [name, link] : model.links_) {
    const auto pose = poses.find(name);
    if (pose == poses.end() || (only && !only->count(name))) continue;
    auto addAll = [&](const auto& elements, const char* what) {
      for (const auto& e : elements) {
        auto shape = shapeOf(e->geometry, meshDir, "link '" + name + "' " + what);
        if (!shape) continue;
        const Eigen::Isometry3d T = frame * pose->second * toEigen(e->origin);
        if (shape->kind == VisualShape::Kind::Mesh) { // the vertices themselves: a turned box's corners overreach
          for (const auto& v : shape->mesh->vertices)
            box.extend(T * v.template cast<double>().cwiseProduct(shape->size));
          continue;
        }
        const Eigen::AlignedBox3d local = boundsInLink(*shape);
        for (int k = 0; k < 8; ++k) box.extend(T * local.corner(Eigen::AlignedBox3d::CornerType(k)));
      }
    };
    if (!link->visual_array.empty())
      addAll(link->visual_array, "visual");
    else
      addAll(link->collision_array, "collision");
  }
  return box;
}

double standingHeight(double low, double movingLow) {
  return std::isfinite(movingLow) ? std::max(0.0, kPartClearance - (movingLow - low)) : 0.0;
}

std::set<std::string> movingLinks(const std::vector<LinkSpec>& links) {
  std::set<std::string> moving;
  for (const LinkSpec& l : links) // parents come before their children
    if (l.movable() || moving.count(l.parent)) moving.insert(l.name);
  return moving;
}

double gravityLoad(const urdf::ModelInterface& model, const std::string& joint,
                   const std::map<std::string, Eigen::Isometry3d>& poses, const Eigen::Isometry3d& frame) {
  const auto j = model.getJoint(joint);
  if (!j) return 0;
  double mass = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(); // sum of mass * centre, world frame
  std::function<void(const urdf::LinkConstSharedPtr&)> add = [&](const urdf::LinkConstSharedPtr& l) {
    if (l->inertial && poses.count(l->name)) {
      mass += l->inertial->mass;
      moment += l->inertial->mass * (frame * poses.at(l->name) * toEigen(l->inertial->origin)).translation();
    }
    for (const auto& c : l->child_links) add(c);
  };
  add(model.getLink(j->child_link_name));
  if (!(mass > 0)) return 0;
  const Eigen::Isometry3d T = frame * poses.at(j->child_link_name);
  const Eigen::Vector3d axis = (T.linear() * axisOf(*j)).normalized();
  const Eigen::Vector3d weight(0, 0, -mass * kGravity);
  if (j->type == urdf::Joint::PRISMATIC) return std::abs(axis.dot(weight));
  const Eigen::Vector3d lever = moment / mass - T.translation();
  return std::abs(axis.dot(lever.cross(weight)));
}

} // namespace adarpg::sim
