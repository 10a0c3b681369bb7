#pragma once
/// The Bullet world: a Featherstone multibody dynamics world stepped at 1/240 s, a table,
/// the articulated bodies loaded from URDF, and the registry of drawable links.
/// Internal to adarpg_sim (it includes Bullet); nothing outside sim/ sees it.
#include "sim/render/Visuals.h"

#include <array>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

class btMultiBodyConstraint;
class btCollisionObject;

namespace urdf {
class ModelInterface;
}

namespace adarpg::sim {

/// Collision groups: the arm never collides with itself; everything else collides.
enum CollisionGroup : int { kGroupStatic = 1, kGroupArm = 2, kGroupObject = 4, kGroupNone = 0 };

/// One articulated body built from a URDF model.
struct Body {
  std::string name;                         ///< e.g. "arm", "bottle"
  btMultiBody* mb = nullptr;                ///< owned by the World
  std::map<std::string, int> linkIndex;     ///< link name -> multibody link index (base = -1)
  std::map<std::string, int> jointIndex;    ///< joint name -> index of its child link
  std::vector<Eigen::Isometry3d> linkToCom; ///< per link index + 1: pose of the COM frame in the link frame
  std::vector<std::int32_t> visualIds;      ///< per link index + 1: id in the camera's link ids
  /// Per link index + 1: id of the link's visual region (VisualRegion), -1 where it has none.
  std::vector<std::int32_t> regionIds;

  /// The camera ids of a link's visuals (multibody link index, base = -1): the link's own and
  /// its region's, each -1 where there is none.
  std::array<std::int32_t, 2> visualIdsOf(int linkIndex) const {
    return {visualIds[std::size_t(linkIndex + 1)], regionIds[std::size_t(linkIndex + 1)]};
  }
  int link(const std::string& linkName) const;   ///< throws when unknown
  int joint(const std::string& jointName) const; ///< throws when unknown
};

/// Visuals of one link that the camera labels apart from the rest of it: those whose URDF
/// `<visual name>` begins with `prefix` (PartNet-Mobility names its visuals after their parts,
/// "handle-8", "drawer_front-9"). They move with the link; the camera's link ids give them
/// their own label, "<body>/<link>:<prefix>", so a drawer's handle can be grounded apart from
/// the drawer.
struct VisualRegion {
  std::string link;
  std::string prefix;
};

class World {
public:
  static constexpr double kTimeStep = 1.0 / 240.0;

  World();
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Builds a multibody from a URDF model: box, cylinder, sphere and mesh geometry (OBJ, STL,
  /// PLY, resolved against `meshDir`; a mesh collides as its convex hull on a link that moves, as
  /// its own triangles on one that never does: stillCollisionShapeOf()). A missing or broken
  /// mesh is refused with the link's name.
  /// `regions`: visuals labelled apart (a link's region that no visual matches has no id).
  Body& addUrdf(const std::string& name, const urdf::ModelInterface& model, const Eigen::Isometry3d& basePose,
                bool fixedBase, CollisionGroup group, const std::string& meshDir = {},
                const std::vector<VisualRegion>& regions = {});
  /// Parses URDF text (adarpg::Error naming `source` when it does not parse).
  static std::shared_ptr<urdf::ModelInterface> parseUrdf(const std::string& xml, const std::string& source);

  Body& body(const std::string& name);
  const std::vector<std::unique_ptr<Body>>& bodies() const { return bodies_; }

  /// Advances `steps` physics steps; pre-step hooks run before each (controllers, mechanisms).
  void step(int steps = 1);
  double time() const { return time_; }
  using Hook = std::function<void()>;
  void addPreStepHook(Hook h) { preStep_.push_back(std::move(h)); }
  void addPostStepHook(Hook h) { postStep_.push_back(std::move(h)); }

  /// World pose of a link frame (URDF link frame, not the COM frame).
  Eigen::Isometry3d linkPose(const Body& b, int link) const;
  /// World pose of a drawable link by its visual id.
  Eigen::Isometry3d visualPose(std::int32_t id) const;
  const std::vector<VisualLink>& visuals() const { return visuals_; }

  /// True when any contact point lies between the two links' colliders.
  bool touching(const Body& a, int linkA, const Body& b, int linkB) const;
  /// How squarely the two links press along `axis` (unit, world frame): the largest |cosine|
  /// between it and the normal of a contact point between them, or -1 when they do not touch.
  double pressAlong(const Body& a, int linkA, const Body& b, int linkB, const Eigen::Vector3d& axis) const;
  btCollisionObject* collider(const Body& b, int link) const;
  /// The table's collider (its top is the plane z = 0).
  const btCollisionObject& tableCollider() const;

  btMultiBodyDynamicsWorld& bullet() { return *world_; }
  void addConstraint(btMultiBodyConstraint* c);
  void removeConstraint(btMultiBodyConstraint* c);

private:
  struct Owned;
  std::unique_ptr<Owned> own_;
  btMultiBodyDynamicsWorld* world_ = nullptr;
  std::vector<std::unique_ptr<Body>> bodies_;
  std::vector<VisualLink> visuals_;
  std::vector<std::pair<const Body*, int>> visualOwner_; ///< visual id -> (body, link)
  std::vector<Hook> preStep_, postStep_;
  double time_ = 0;
};

/// Moves a multibody's colliders to its joint positions as set (setJointPos), without a step.
void updateColliders(btMultiBody& mb);

Eigen::Isometry3d toEigen(const btTransform& t);
btTransform toBullet(const Eigen::Isometry3d& t);

} // namespace adarpg::sim
