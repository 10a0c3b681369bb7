#include "sim/objects/JointSweep.h"
#include "sim/physics/World.h"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

namespace adarpg::sim {
namespace {

constexpr double kAngleStep = 2 * M_PI / 180, kSlideStep = 0.005;

// The lowest point (world z) of a shape at `T` and where it lies: a convex shape's supporting
// vertex downward (its margin included: the surface it collides with), a compound's lowest
// child's; another shape's box.
btVector3 lowest(const btCollisionShape& shape, const btTransform& T) {
  if (shape.isCompound()) {
    const auto& c = static_cast<const btCompoundShape&>(shape);
    btVector3 low(0, 0, BT_LARGE_FLOAT);
    for (int i = 0; i < c.getNumChildShapes(); ++i) {
      const btVector3 p = lowest(*c.getChildShape(i), T * c.getChildTransform(i));
      if (p.z() < low.z()) low = p;
    }
    return low;
  }
  if (shape.isConvex()) {
    const btVector3 down = T.getBasis().transpose() * btVector3(0, 0, -1);
    return T * static_cast<const btConvexShape&>(shape).localGetSupportingVertex(down);
  }
  btVector3 min, max;
  shape.getAabb(T, min, max);
  return min;
}

} // namespace

std::vector<SweepContact> sweepJoint(World& world, Body& body, int jointLink, double lower, double upper, double start,
                                     bool revolute) {
  btMultiBody& mb = *body.mb;
  // The links the joint carries: its child and every link below it.
  std::vector<const btCollisionObject*> moving;
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    int up = i;
    while (up >= 0 && up != jointLink) up = mb.getParent(up);
    if (up == jointLink && mb.getLink(i).m_collider) moving.push_back(mb.getLink(i).m_collider);
  }
  // How far below the table's top the moving links reach, where the table is under them.
  btVector3 tableMin, tableMax;
  world.tableCollider().getCollisionShape()->getAabb(world.tableCollider().getWorldTransform(), tableMin, tableMax);
  const auto depthInTable = [&] {
    double depth = 0;
    for (const btCollisionObject* m : moving) {
      const btVector3 p = lowest(*m->getCollisionShape(), m->getWorldTransform());
      if (p.x() >= tableMin.x() && p.x() <= tableMax.x() && p.y() >= tableMin.y() && p.y() <= tableMax.y())
        depth = std::max(depth, double(tableMax.z() - p.z()));
    }
    return depth;
  };
  const btScalar was = mb.getJointPos(jointLink);
  mb.setJointPos(jointLink, btScalar(start));
  updateColliders(mb);
  const double atStart = depthInTable();

  std::vector<SweepContact> met;
  const double step = revolute ? kAngleStep : kSlideStep;
  for (const double to : {lower, upper}) {
    const double length = std::abs(to - start);
    if (length < 1e-9) continue;
    const int n = std::max(1, int(std::ceil(length / step)));
    SweepContact way;
    way.to = to;
    bool meets = false;
    for (int k = 1; k <= n; ++k) {
      const double q = start + (to - start) * k / n;
      mb.setJointPos(jointLink, btScalar(q));
      updateColliders(mb);
      const double sink = depthInTable() - atStart;
      if (sink > kMeetDepth && !meets) {
        meets = true;
        way.meetsAt = q;
      }
      way.deepest = std::max(way.deepest, sink);
      if (2 * k <= n) way.halfway = std::max(way.halfway, sink);
    }
    if (meets) met.push_back(way);
  }
  mb.setJointPos(jointLink, was);
  updateColliders(mb);
  return met;
}

} // namespace adarpg::sim
