#include "sim/objects/JointOverrides.h"

#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>

namespace adarpg::sim {
namespace {

LinkSpec* movableJoint(const ObjectReader& rd, std::vector<LinkSpec>& links, const std::string& joint,
                       const std::string& field) {
  for (auto& l : links)
    if (l.joint == joint) {
      if (!l.movable()) rd.fail(field, "joint '" + joint + "' is fixed");
      return &l;
    }
  rd.fail(field, "no joint named '" + joint + "'");
}

std::string number(double v) {
  std::string s = std::to_string(v);
  return s;
}

} // namespace

void applyJointOverrides(const ObjectReader& rd, const Json& file, std::vector<LinkSpec>& links) {
  if (file.contains("limits")) {
    if (!file["limits"].is_object()) rd.fail("limits", "expected an object of joint: [lower, upper]");
    for (const auto& [joint, v] : file["limits"].items()) {
      const std::string field = "limits." + joint;
      LinkSpec* l = movableJoint(rd, links, joint, field);
      if (!v.is_array() || v.size() != 2) rd.fail(field, "expected [lower, upper]");
      l->lower = rd.num(v[0], field + "[0]");
      l->upper = rd.num(v[1], field + "[1]");
      if (!(l->lower < l->upper)) rd.fail(field, "lower must be below upper");
      if (l->jointType == "continuous") l->jointType = "revolute"; // limits given: no longer free
    }
  }
  for (auto& l : links)
    if (l.movable()) l.start = std::clamp(0.0, l.lower, l.upper);
  if (file.contains("start")) {
    if (!file["start"].is_object()) rd.fail("start", "expected an object of joint: position");
    for (const auto& [joint, v] : file["start"].items()) {
      const std::string field = "start." + joint;
      LinkSpec* l = movableJoint(rd, links, joint, field);
      l->start = rd.num(v, field);
      if (l->start < l->lower || l->start > l->upper)
        rd.fail(field, number(l->start) + " lies outside the joint's limits [" + number(l->lower) + ", " +
                           number(l->upper) + "]");
    }
  }
}

void applyJointDynamics(const ObjectReader& rd, const Json& file, const urdf::ModelInterface& model,
                        std::vector<LinkSpec>& links, const std::function<double(const std::string&)>& holdTorque) {
  for (auto& l : links) {
    if (!l.movable()) continue;
    const auto joint = model.getJoint(l.joint);
    const bool prismatic = l.jointType == "prismatic";
    if (joint && joint->dynamics) {
      l.friction = joint->dynamics->friction;
      l.damping = joint->dynamics->damping;
    } else {
      l.friction = std::max(prismatic ? JointDefaults::kPrismaticFloor : JointDefaults::kRevoluteFloor,
                            JointDefaults::kHoldMargin * holdTorque(l.joint));
      l.damping = prismatic ? JointDefaults::kPrismaticDamping : JointDefaults::kRevoluteDamping;
    }
  }
  for (const char* key : {"joint_friction", "joint_damping"}) {
    if (!file.contains(key)) continue;
    if (!file[key].is_object()) rd.fail(key, "expected an object of joint: value");
    for (const auto& [joint, v] : file[key].items()) {
      const std::string field = std::string(key) + "." + joint;
      LinkSpec* l = movableJoint(rd, links, joint, field);
      const double x = rd.num(v, field);
      if (!(x >= 0)) rd.fail(field, "must not be negative");
      (std::string(key) == "joint_friction" ? l->friction : l->damping) = x;
    }
  }
}

} // namespace adarpg::sim
