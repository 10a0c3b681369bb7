#include "sim/objects/ScrewThreads.h"

#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace adarpg::sim {
namespace {

// Axes this close to parallel (cosine of 5 degrees) are one axis.
constexpr double kParallel = 0.9962;

const LinkSpec* jointNamed(const std::vector<LinkSpec>& links, const std::string& joint) {
  for (const auto& l : links)
    if (l.joint == joint) return &l;
  return nullptr;
}

bool turns(const LinkSpec& l) { return l.jointType == "revolute" || l.jointType == "continuous"; }

// A name the rule expressions can read as a variable.
bool variableName(const std::string& s) {
  return !s.empty() && !std::isdigit(static_cast<unsigned char>(s[0])) && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

Eigen::Vector3d axisOf(const urdf::Joint& j) { return Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized(); }

/// The rotation of a joint's frame in its parent link's frame.
Eigen::Quaterniond originOf(const urdf::Joint& j) {
  const auto& r = j.parent_to_joint_origin_transform.rotation;
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z);
}

} // namespace

std::vector<ScrewThread> screwThreads(const urdf::ModelInterface& model, const std::vector<LinkSpec>& links,
                                      const std::vector<Rule>& declared) {
  std::vector<ScrewThread> out;
  for (const auto& between : links) {
    const auto link = model.getLink(between.name);
    if (!link || !between.movable() || !link->visual_array.empty() || !link->collision_array.empty() ||
        link->child_joints.size() != 1)
      continue;
    const auto& outerJoint = *link->child_joints.front();
    const LinkSpec* outer = jointNamed(links, outerJoint.name);
    if (!outer || !outer->movable() || !link->parent_joint) continue;
    // The two joints' axes in the frame of the link between them: the first joint's axis is
    // given in it, the second's in its child's frame, turned by the second joint's origin.
    const Eigen::Vector3d inAxis = axisOf(*link->parent_joint);
    const Eigen::Vector3d outAxis = originOf(outerJoint) * axisOf(outerJoint);
    const LinkSpec* slide = between.jointType == "prismatic" ? &between : outer;
    const LinkSpec* turn = slide == &between ? outer : &between;
    if (slide->jointType != "prismatic" || !turns(*turn) || std::abs(inAxis.dot(outAxis)) < kParallel) continue;
    if (!variableName(turn->joint)) continue; // the lock's condition could not name it
    if (std::any_of(declared.begin(), declared.end(), [&](const Rule& r) { return r.joint == slide->joint; })) continue;
    const Eigen::Vector3d slideAxis = slide == &between ? inAxis : outAxis;
    const Eigen::Vector3d turnAxis = turn == &between ? inAxis : outAxis;
    const double opens = (slide->upper - slide->start) >= (slide->start - slide->lower) ? 1.0 : -1.0;
    out.push_back({slide->joint, turn->joint, turnAxis.dot(opens * slideAxis) > 0 ? 1.0 : -1.0});
  }
  return out;
}

Rule threadLock(const ScrewThread& thread, const std::vector<LinkSpec>& links, double turns) {
  const LinkSpec* turn = jointNamed(links, thread.turn);
  std::ostringstream when;
  when.precision(17);
  when << (thread.unscrew > 0 ? "" : "-") << "(" << thread.turn << " - (" << (turn ? turn->start : 0.0) << ")) < "
       << 2 * M_PI * turns;
  Rule r;
  r.kind = Rule::Kind::Lock;
  r.joint = thread.slide;
  r.when = when.str();
  r.latch = true;
  return r;
}

} // namespace adarpg::sim
