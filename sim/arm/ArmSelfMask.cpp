#include "sim/arm/ArmSelfMask.h"
#include "core/common/Error.h"
#include "sim/physics/World.h"
#include "sim/render/OffscreenRenderer.h"

#include <QFile>
#include <urdf_model/model.h>

#include <cmath>
#include <map>

namespace adarpg::sim {

struct ArmSelfMask::Impl {
  std::string source;
  std::shared_ptr<urdf::ModelInterface> model;
  World world; ///< the arm alone, never stepped: its links posed by the joints set
  Body* arm = nullptr;
  std::vector<VisualLink> links;    ///< the arm's drawable links (not the world's table)
  std::vector<std::string> movable; ///< revolute, continuous and prismatic joints, from the base outward
  std::unique_ptr<OffscreenRenderer> renderer;
  int width = 0, height = 0; ///< the renderer's size

  /// The model's joint for a reported name: the same name, or the one the name ends with.
  std::string jointFor(const std::string& reported) const {
    if (arm->jointIndex.count(reported)) return reported;
    std::string best;
    for (const auto& m : movable)
      if (reported.size() > m.size() && reported.compare(reported.size() - m.size(), m.size(), m) == 0 &&
          m.size() > best.size())
        best = m;
    if (best.empty()) throw Error("robot", source + " has no joint '" + reported + "' (nor one its name ends with)");
    return best;
  }

  void pose(const JointState& js) {
    if (js.names.empty() && js.positions.size() > movable.size())
      throw Error("robot", "the robot reports " + std::to_string(js.positions.size()) + " joints, " + source +
                               " moves " + std::to_string(movable.size()));
    std::map<std::string, double> q;
    for (std::size_t i = 0; i < js.positions.size(); ++i)
      q[js.names.empty() ? movable[i] : jointFor(js.names[i])] = js.positions[i];
    if (js.gripperWidth >= 0)
      for (const auto& m : movable)
        if (!q.count(m) && m.find("finger") != std::string::npos && model->getJoint(m)->type == urdf::Joint::PRISMATIC)
          q[m] = js.gripperWidth / 2;
    for (const auto& [name, v] : q) arm->mb->setJointPos(arm->joint(name), btScalar(v));
    updateColliders(*arm->mb);
  }
};

namespace {

std::string embeddedArm() {
  QFile f(":/robots/arm7.urdf");
  if (!f.open(QIODevice::ReadOnly)) throw Error("sim", "the embedded arm model :/robots/arm7.urdf is missing");
  return f.readAll().toStdString();
}

} // namespace

ArmSelfMask::ArmSelfMask(const std::string& urdf, const std::string& source, const std::string& meshDir)
    : d(std::make_unique<Impl>()) {
  d->source = urdf.empty() ? std::string("arm7.urdf") : source;
  d->model = World::parseUrdf(urdf.empty() ? embeddedArm() : urdf, d->source);
  d->arm = &d->world.addUrdf("arm", *d->model, Eigen::Isometry3d::Identity(), true, kGroupArm, meshDir);
  std::map<int, std::string> byLink; // joint index order is the model's depth-first order from the base
  for (const auto& [name, link] : d->arm->jointIndex) {
    const auto type = d->model->getJoint(name)->type;
    if (type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS || type == urdf::Joint::PRISMATIC)
      byLink[link] = name;
  }
  for (const auto& [link, name] : byLink) d->movable.push_back(name);
  for (const VisualLink& l : d->world.visuals())
    if (l.name.rfind("arm/", 0) == 0) d->links.push_back(l);
}

ArmSelfMask::~ArmSelfMask() = default;

std::string ArmSelfMask::name() const { return d->source + " at the measured joints"; }

std::vector<std::uint8_t> ArmSelfMask::draw(const Frame& frame, const JointState& joints) {
  d->pose(joints);
  if (!d->renderer || d->width != frame.width || d->height != frame.height) {
    // One renderer a frame size: EGL and VTK are made once.
    d->renderer.reset();
    d->renderer = std::make_unique<OffscreenRenderer>(frame.width, frame.height);
    d->renderer->setLinks(d->links);
    d->width = frame.width;
    d->height = frame.height;
  }
  Intrinsics K = frame.K;
  K.width = frame.width;
  K.height = frame.height;
  d->renderer->setCamera(K, frame.T_world_cam);
  const Frame drawn = d->renderer->render([this](std::int32_t id) { return d->world.visualPose(id); });
  std::vector<std::uint8_t> mask(drawn.linkIds.size(), 0);
  const bool measured = frame.depth.size() == mask.size();
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (drawn.linkIds[i] < 0) continue;
    const float seen = measured ? frame.depth[i] : NAN;
    mask[i] = !(std::isfinite(seen) && seen > 0 && seen < drawn.depth[i] - kOcclusionMargin);
  }
  return mask;
}

} // namespace adarpg::sim
