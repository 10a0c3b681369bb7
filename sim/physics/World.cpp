#include "sim/physics/World.h"
#include "core/common/Error.h"
#include "core/robot/Environment.h"
#include "sim/physics/CollisionShapes.h"
#include "sim/physics/FaceContacts.h"
#include "sim/physics/UrdfGeometry.h"
#include "sim/physics/UrdfPose.h"

#include <algorithm>
#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btDefaultMotionState.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace adarpg::sim {

Eigen::Isometry3d toEigen(const btTransform& t) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  e.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  e.translation() = Eigen::Vector3d(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  return e;
}

btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  return btTransform(
      btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())),
      btVector3(btScalar(t.translation().x()), btScalar(t.translation().y()), btScalar(t.translation().z())));
}

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

btQuaternion btq(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}

int collisionMask(CollisionGroup g) {
  switch (g) {
  case kGroupStatic: return kGroupArm | kGroupObject;
  case kGroupArm: return kGroupStatic | kGroupObject;
  case kGroupObject: return kGroupStatic | kGroupArm | kGroupObject;
  default: return 0;
  }
}

// Whether `a` may touch `b`, by both of Bullet's rules. btMultiBodyLinkCollider answers for the
// links of a body (its own links never touch each other) without looking at the list that
// setIgnoreCollisionCheck fills, so a pair told to ignore each other (a held part and the
// fingers holding it) went on colliding. And Bullet stops asking the collider at all once that
// list is emptied again, so two links of a body that had each been held met each other: a
// cap's hull, which holds the bottle's neck, met the neck's every triangle.
bool mayTouch(const btCollisionObject* a, const btCollisionObject* b) {
  return a->btCollisionObject::checkCollideWithOverride(b) && a->checkCollideWithOverride(b);
}

// The near phase asks both rules itself, and empties a pair's contacts from before it was told
// to ignore it, which the solver would go on solving.
void nearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info) {
  const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
  if (mayTouch(a, b) && mayTouch(b, a)) {
    btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
    return;
  }
  if (!pair.m_algorithm) return;
  btManifoldArray manifolds;
  pair.m_algorithm->getAllContactManifolds(manifolds);
  for (int i = 0; i < manifolds.size(); ++i) manifolds[i]->clearManifold();
}

} // namespace

struct World::Owned {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  FaceContacts faceContacts{dispatcher}; // outlives the world, whose contact algorithms it makes
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> colliders;
  std::vector<std::unique_ptr<btMultiBody>> multibodies;
  std::unique_ptr<btRigidBody> table;
  std::unique_ptr<btDefaultMotionState> tableMotion;
};

int Body::link(const std::string& n) const {
  auto it = linkIndex.find(n);
  if (it == linkIndex.end()) throw Error("sim", "body '" + name + "' has no link '" + n + "'");
  return it->second;
}

int Body::joint(const std::string& n) const {
  auto it = jointIndex.find(n);
  if (it == jointIndex.end()) throw Error("sim", "body '" + name + "' has no joint '" + n + "'");
  return it->second;
}

World::World() : own_(std::make_unique<Owned>()) {
  own_->world = std::make_unique<btMultiBodyDynamicsWorld>(&own_->dispatcher, &own_->broadphase, &own_->solver,
                                                           &own_->config);
  world_ = own_->world.get();
  own_->dispatcher.setNearCallback(nearCallback);
  world_->setGravity(btVector3(0, 0, btScalar(-9.81)));
  world_->getSolverInfo().m_numIterations = 150;
  FaceContacts::apply(world_->getDispatchInfo());

  // The table: its top is the plane z = 0, the robot's base stands on it.
  const Eigen::Vector3d half(0.7, 0.8, 0.025);
  auto shape = std::make_unique<btBoxShape>(bt(half));
  withFaces(*shape);
  own_->tableMotion = std::make_unique<btDefaultMotionState>(
      btTransform(btQuaternion::getIdentity(), btVector3(btScalar(0.35), 0, btScalar(-half.z()))));
  own_->table = std::make_unique<btRigidBody>(
      btRigidBody::btRigidBodyConstructionInfo(0, own_->tableMotion.get(), shape.get()));
  own_->table->setFriction(1.0);
  world_->addRigidBody(own_->table.get(), kGroupStatic, collisionMask(kGroupStatic));
  own_->shapes.push_back(std::move(shape));

  VisualLink table;
  table.id = 0;
  table.name = "table/top";
  VisualShape top;
  top.kind = VisualShape::Kind::Box;
  top.size = 2 * half;
  top.origin.translation() = Eigen::Vector3d(0.35, 0, -half.z());
  top.rgb = Eigen::Vector3f(0.62f, 0.52f, 0.42f);
  table.shapes.push_back(top);
  visuals_.push_back(table);
  visualOwner_.push_back({nullptr, -1});
}

World::~World() {
  // Bullet objects refer to each other: remove constraints and bodies before freeing them.
  for (int i = world_->getNumMultiBodyConstraints() - 1; i >= 0; --i)
    world_->removeMultiBodyConstraint(world_->getMultiBodyConstraint(i));
  for (auto& c : own_->colliders) world_->removeCollisionObject(c.get());
  for (auto& mb : own_->multibodies) world_->removeMultiBody(mb.get());
  world_->removeRigidBody(own_->table.get());
}

std::shared_ptr<urdf::ModelInterface> World::parseUrdf(const std::string& xml, const std::string& source) {
  auto model = urdf::parseURDF(xml);
  if (!model) throw Error("sim", source + ": not a valid URDF document (see the parser message above)");
  // urdfdom accepts a link that two joints name as their child (walking that "tree" never ends)
  // and links whose joints close a loop (they hang from nothing). Each link has one parent joint,
  // and every link hangs from the root.
  std::map<std::string, std::string> parentJoint;
  for (const auto& [name, joint] : model->joints_) {
    const auto [it, fresh] = parentJoint.emplace(joint->child_link_name, name);
    if (!fresh)
      throw Error("sim", source + ": link '" + joint->child_link_name + "' is the child of two joints ('" + it->second +
                             "' and '" + name + "'); a URDF is a tree, each link has one parent joint");
  }
  std::set<std::string> reached;
  std::vector<urdf::LinkConstSharedPtr> open{model->getRoot()};
  while (!open.empty()) {
    const auto link = open.back();
    open.pop_back();
    if (!link || !reached.insert(link->name).second) continue;
    for (const auto& c : link->child_links) open.push_back(c);
  }
  for (const auto& [name, link] : model->links_)
    if (!reached.count(name))
      throw Error("sim", source + ": link '" + name + "' does not hang from the root link '" + model->getRoot()->name +
                             "' (its joints form a loop)");
  return model;
}

Body& World::addUrdf(const std::string& name, const urdf::ModelInterface& model, const Eigen::Isometry3d& basePose,
                     bool fixedBase, CollisionGroup group, const std::string& meshDir,
                     const std::vector<VisualRegion>& regions) {
  auto root = model.getRoot();
  if (!root) throw Error("sim", name + ": URDF has no root link");

  // Depth-first order: every parent gets its index before its children.
  std::vector<urdf::LinkConstSharedPtr> order;
  std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& l) {
    order.push_back(l);
    for (const auto& c : l->child_links) visit(c);
  };
  visit(root);

  auto body = std::make_unique<Body>();
  body->name = name;
  const int nLinks = static_cast<int>(order.size()) - 1;
  std::vector<double> masses(order.size());
  std::vector<Eigen::Vector3d> inertias(order.size());
  body->linkToCom.resize(order.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& l = order[i];
    body->linkIndex[l->name] = static_cast<int>(i) - 1;
    if (l->inertial) {
      masses[i] = l->inertial->mass;
      inertias[i] = Eigen::Vector3d(l->inertial->ixx, l->inertial->iyy, l->inertial->izz);
      body->linkToCom[i] = toEigen(l->inertial->origin);
    } else {
      masses[i] = 0.01;
      inertias[i] = Eigen::Vector3d::Constant(1e-5);
    }
    if (i > 0 && (masses[i] <= 0 || inertias[i].minCoeff() <= 0))
      throw Error("sim", name + ": link '" + l->name + "' needs a positive mass and inertia");
  }

  auto mbOwned = std::make_unique<btMultiBody>(nLinks, btScalar(fixedBase ? 0 : masses[0]),
                                               bt(fixedBase ? Eigen::Vector3d::Zero() : inertias[0]), fixedBase, false);
  btMultiBody* mb = mbOwned.get();
  mb->setBaseWorldTransform(toBullet(basePose * body->linkToCom[0]));

  for (int i = 1; i <= nLinks; ++i) {
    const auto& l = order[i];
    const auto& j = l->parent_joint;
    const int parent = body->linkIndex.at(l->getParent()->name);
    body->jointIndex[j->name] = i - 1;
    const Eigen::Isometry3d offsetInA = body->linkToCom[parent + 1].inverse() *
                                        toEigen(j->parent_to_joint_origin_transform);
    const Eigen::Isometry3d offsetInB = body->linkToCom[i].inverse();
    const btQuaternion rotParentToThis = btq(offsetInB.rotation() * offsetInA.rotation().transpose());
    const Eigen::Vector3d axis = offsetInB.rotation() * Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
    const btScalar m = btScalar(masses[i]);
    switch (j->type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      mb->setupRevolute(i - 1, m, bt(inertias[i]), parent, rotParentToThis, bt(axis), bt(offsetInA.translation()),
                        bt(-offsetInB.translation()), true);
      break;
    case urdf::Joint::PRISMATIC:
      mb->setupPrismatic(i - 1, m, bt(inertias[i]), parent, rotParentToThis, bt(axis), bt(offsetInA.translation()),
                         bt(-offsetInB.translation()), true);
      break;
    case urdf::Joint::FIXED:
      mb->setupFixed(i - 1, m, bt(inertias[i]), parent, rotParentToThis, bt(offsetInA.translation()),
                     bt(-offsetInB.translation()));
      break;
    default:
      throw Error("sim", name + ": joint '" + j->name +
                             "' has a type this simulator does not support "
                             "(revolute, continuous, prismatic and fixed are)");
    }
  }
  mb->finalizeMultiDof();
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  mb->setHasSelfCollision(false);
  world_->addMultiBody(mb);

  // Links that never move: the base of a fixed body and what hangs from it by fixed joints only.
  std::vector<bool> still(order.size(), fixedBase);
  for (std::size_t i = 1; i < order.size(); ++i)
    still[i] = still[std::size_t(body->linkIndex.at(order[i]->getParent()->name) + 1)] &&
               order[i]->parent_joint->type == urdf::Joint::FIXED;

  // Colliders: every link gets one (a link without a collider never moves).
  body->visualIds.assign(order.size(), -1);
  body->regionIds.assign(order.size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& l = order[i];
    const int linkIdx = static_cast<int>(i) - 1;
    auto compound = std::make_unique<btCompoundShape>();
    const Eigen::Isometry3d comToLink = body->linkToCom[i].inverse();
    VisualLink vis, region;
    const auto regionOf = std::find_if(regions.begin(), regions.end(),
                                       [&](const VisualRegion& r) { return r.link == l->name; });
    for (const auto& c : l->collision_array) {
      if (!c->geometry) continue;
      const auto prim = shapeOf(c->geometry, meshDir, name + ": link '" + l->name + "' collision");
      if (!prim) continue;
      std::unique_ptr<btCollisionShape> s = still[i] ? stillCollisionShapeOf(*prim) : collisionShapeOf(*prim);
      s->setMargin(kShapeMargin);
      withFaces(*s);
      compound->addChildShape(toBullet(comToLink * toEigen(c->origin)), s.get());
      own_->shapes.push_back(std::move(s));
    }
    const bool collides = compound->getNumChildShapes() > 0;
    if (!collides) {
      auto s = std::make_unique<btSphereShape>(btScalar(0.001));
      compound->addChildShape(btTransform::getIdentity(), s.get());
      own_->shapes.push_back(std::move(s));
    }
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, linkIdx);
    col->setCollisionShape(compound.get());
    col->setFriction(1.0);
    col->setRollingFriction(0.0);
    const CollisionGroup g = collides ? group : kGroupNone;
    world_->addCollisionObject(col.get(), g, collides ? collisionMask(group) : 0);
    if (linkIdx < 0)
      mb->setBaseCollider(col.get());
    else
      mb->getLink(linkIdx).m_collider = col.get();
    own_->colliders.push_back(std::move(col));
    own_->shapes.push_back(std::move(compound));

    for (const auto& v : l->visual_array) {
      auto prim = shapeOf(v->geometry, meshDir, name + ": link '" + l->name + "' visual");
      if (!prim) continue;
      prim->origin = toEigen(v->origin);
      // A URDF colour wins over the mesh file's materials; urdfdom leaves a material that gives
      // only a texture (not drawn) at its default black.
      const auto& m = v->material;
      const bool onlyTexture = m && !m->texture_filename.empty() && m->color.r == 0 && m->color.g == 0 &&
                               m->color.b == 0 && m->color.a == 1;
      if (m && !onlyTexture) {
        prim->rgb = Eigen::Vector3f(m->color.r, m->color.g, m->color.b);
        prim->meshMaterials = false;
      }
      const bool inRegion = regionOf != regions.end() && v->name.rfind(regionOf->prefix, 0) == 0;
      (inRegion ? region : vis).shapes.push_back(*prim);
    }
    if (!vis.shapes.empty()) {
      vis.id = static_cast<std::int32_t>(visuals_.size());
      vis.name = name + "/" + l->name;
      body->visualIds[i] = vis.id;
      visuals_.push_back(std::move(vis));
      visualOwner_.push_back({body.get(), linkIdx});
    }
    if (!region.shapes.empty()) {
      region.id = static_cast<std::int32_t>(visuals_.size());
      region.name = name + "/" + partLabel(l->name, regionOf->prefix);
      body->regionIds[i] = region.id;
      visuals_.push_back(std::move(region));
      visualOwner_.push_back({body.get(), linkIdx});
    }
  }
  updateColliders(*mb);

  body->mb = mb;
  own_->multibodies.push_back(std::move(mbOwned));
  bodies_.push_back(std::move(body));
  return *bodies_.back();
}

Body& World::body(const std::string& name) {
  for (auto& b : bodies_)
    if (b->name == name) return *b;
  throw Error("sim", "no body named '" + name + "' in the world");
}

void World::step(int steps) {
  for (int s = 0; s < steps; ++s) {
    for (auto& h : preStep_) h();
    world_->stepSimulation(btScalar(kTimeStep), 0, btScalar(kTimeStep));
    time_ += kTimeStep;
    for (auto& h : postStep_) h();
  }
}

Eigen::Isometry3d World::linkPose(const Body& b, int link) const {
  const btTransform com = link < 0 ? b.mb->getBaseWorldTransform()
                                   : b.mb->getLink(link).m_collider->getWorldTransform();
  return toEigen(com) * b.linkToCom[static_cast<std::size_t>(link + 1)].inverse();
}

Eigen::Isometry3d World::visualPose(std::int32_t id) const {
  if (id < 0 || id >= static_cast<std::int32_t>(visualOwner_.size())) return Eigen::Isometry3d::Identity();
  const auto& [b, link] = visualOwner_[static_cast<std::size_t>(id)];
  return b ? linkPose(*b, link) : Eigen::Isometry3d::Identity();
}

btCollisionObject* World::collider(const Body& b, int link) const {
  return link < 0 ? static_cast<btCollisionObject*>(b.mb->getBaseCollider())
                  : static_cast<btCollisionObject*>(b.mb->getLink(link).m_collider);
}

const btCollisionObject& World::tableCollider() const { return *own_->table; }

void updateColliders(btMultiBody& mb) {
  btAlignedObjectArray<btQuaternion> w2l;
  btAlignedObjectArray<btVector3> origin;
  mb.updateCollisionObjectWorldTransforms(w2l, origin);
}

bool World::touching(const Body& a, int linkA, const Body& b, int linkB) const {
  return pressAlong(a, linkA, b, linkB, Eigen::Vector3d::UnitZ()) >= 0;
}

double World::pressAlong(const Body& a, int linkA, const Body& b, int linkB, const Eigen::Vector3d& axis) const {
  const btCollisionObject* ca = collider(a, linkA);
  const btCollisionObject* cb = collider(b, linkB);
  const btVector3 along(btScalar(axis.x()), btScalar(axis.y()), btScalar(axis.z()));
  auto* d = world_->getDispatcher();
  double best = -1;
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    const bool pair = (m->getBody0() == ca && m->getBody1() == cb) || (m->getBody0() == cb && m->getBody1() == ca);
    if (!pair) continue;
    for (int k = 0; k < m->getNumContacts(); ++k)
      if (const btManifoldPoint& c = m->getContactPoint(k); c.getDistance() < btScalar(0.002))
        best = std::max(best, double(std::abs(c.m_normalWorldOnB.dot(along))));
  }
  return best;
}

void World::addConstraint(btMultiBodyConstraint* c) { world_->addMultiBodyConstraint(c); }
void World::removeConstraint(btMultiBodyConstraint* c) { world_->removeMultiBodyConstraint(c); }

} // namespace adarpg::sim
