#include "sim/physics/FaceContacts.h"

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/CollisionShapes/btPolyhedralConvexShape.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>
#include <initializer_list>
#include <new>

namespace adarpg::sim {
namespace {

/// How far apart along an axis a triangle must be before its faces are not clipped: a
/// hundredth of a millimetre, well above single precision at the arm's reach.
constexpr btScalar kApartSlack = btScalar(1e-5);

/// One of a triangle's two faces, facing `normal` (a unit vector), as a polyhedron's face.
btFace faceOf(const btVector3 (&v)[3], const btVector3& normal, std::initializer_list<int> order) {
  btFace f;
  for (int i : order) f.m_indices.push_back(i);
  f.m_plane[0] = normal.x();
  f.m_plane[1] = normal.y();
  f.m_plane[2] = normal.z();
  f.m_plane[3] = -normal.dot(v[0]);
  return f;
}

/// A triangle as a flat polyhedron (two faces, three edges), in the triangle's own frame. It
/// holds no box inside (nothing to test containment of), so none is searched for.
btConvexPolyhedron polyhedronOf(const btTriangleShape& t) {
  btConvexPolyhedron p;
  const btVector3(&v)[3] = t.m_vertices1;
  for (const btVector3& x : v) p.m_vertices.push_back(x);
  btVector3 normal = (v[1] - v[0]).cross(v[2] - v[0]);
  normal.safeNormalize();
  p.m_faces.push_back(faceOf(v, normal, {0, 1, 2}));
  p.m_faces.push_back(faceOf(v, -normal, {0, 2, 1}));
  for (int i = 0; i < 3; ++i) p.m_uniqueEdges.push_back((v[(i + 1) % 3] - v[i]).safeNormalize());
  p.m_localCenter = (v[0] + v[1] + v[2]) / 3;
  p.mC = p.m_localCenter;
  p.m_extents = p.mE = btVector3(0, 0, 0);
  p.m_radius = 0;
  return p;
}

/// Whether a polyhedron stands clear of a triangle along the polyhedron's own axes (by its
/// box, margin included, which holds a hull's vertices) or the triangle's normal. Convex shapes
/// apart along any axis do not touch, so the search for a separating axis would find one too.
/// That search projects both shapes on every face and pair of edges, dozens of times this test,
/// and most triangles in a hull's bounds do not touch it.
bool apart(const btConvexShape& convex, const btConvexPolyhedron& hull, const btTransform& at,
           const btTriangleShape& triangle, const btTransform& triangleAt) {
  btVector3 low, high;
  convex.getAabb(btTransform::getIdentity(), low, high);
  const btTransform toHull = at.inverseTimes(triangleAt);
  btVector3 v[3];
  for (int i = 0; i < 3; ++i) v[i] = toHull * triangle.m_vertices1[i];
  for (int k = 0; k < 3; ++k) {
    const btScalar lo = std::min({v[0][k], v[1][k], v[2][k]}), hi = std::max({v[0][k], v[1][k], v[2][k]});
    if (lo > high[k] + kApartSlack || hi < low[k] - kApartSlack) return true;
  }
  const btVector3 normal = (v[1] - v[0]).cross(v[2] - v[0]);
  const btScalar length = normal.length();
  if (length <= SIMD_EPSILON) return false;
  const btScalar plane = normal.dot(v[0]);
  btScalar lo = SIMD_INFINITY, hi = -SIMD_INFINITY;
  for (int i = 0; i < hull.m_vertices.size(); ++i) {
    const btScalar d = normal.dot(hull.m_vertices[i]);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return lo > plane + kApartSlack * length || hi < plane - kApartSlack * length;
}

/// Contacts of a convex polyhedron (body 0) with one of a mesh's triangles (body 1), found by
/// clipping the triangle against the polyhedron's faces along their separating axis. Bullet's
/// own clipping builds the triangle's polyhedron in full for every triangle, searching a box
/// inside it that a flat triangle cannot hold: two thirds of an episode's time with a pot's mesh
/// beside the hand. A shape without faces (withFaces()) is met by the distance test.
class TriangleContacts : public btActivatingCollisionAlgorithm {
public:
  TriangleContacts(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* a,
                   const btCollisionObjectWrapper* b, btConvexPenetrationDepthSolver* penetration)
      : btActivatingCollisionAlgorithm(ci, a, b), manifold_(ci.m_manifold), penetration_(penetration) {
    if (!manifold_) {
      manifold_ = m_dispatcher->getNewManifold(a->getCollisionObject(), b->getCollisionObject());
      own_ = true;
    }
  }
  ~TriangleContacts() override {
    if (own_ && manifold_) m_dispatcher->releaseManifold(manifold_);
  }

  void processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b, const btDispatcherInfo&,
                        btManifoldResult* out) override {
    if (!manifold_) return;
    out->setPersistentManifold(manifold_);
    const auto* convex = static_cast<const btPolyhedralConvexShape*>(a->getCollisionShape());
    const auto* triangle = static_cast<const btTriangleShape*>(b->getCollisionShape());
    const btScalar threshold = manifold_->getContactBreakingThreshold() + out->m_closestPointDistanceThreshold;
    if (const btConvexPolyhedron* hull = convex->getConvexPolyhedron()) {
      if (apart(*convex, *hull, a->getWorldTransform(), *triangle, b->getWorldTransform())) return;
      const btConvexPolyhedron flat = polyhedronOf(*triangle);
      btVector3 axis;
      if (btPolyhedralContactClipping::findSeparatingAxis(*hull, flat, a->getWorldTransform(), b->getWorldTransform(),
                                                          axis, *out)) {
        btVertexArray face, scratch;
        for (const btVector3& v : triangle->m_vertices1) face.push_back(b->getWorldTransform() * v);
        btPolyhedralContactClipping::clipFaceAgainstHull(axis, *hull, a->getWorldTransform(), face, scratch,
                                                         btScalar(-1e30), threshold, *out);
      }
    } else {
      btVoronoiSimplexSolver simplex;
      btGjkPairDetector distance(convex, triangle, &simplex, penetration_);
      btGjkPairDetector::ClosestPointInput in;
      in.m_transformA = a->getWorldTransform();
      in.m_transformB = b->getWorldTransform();
      const btScalar reach = convex->getMargin() + triangle->getMargin() + threshold;
      in.m_maximumDistanceSquared = reach * reach;
      distance.getClosestPoints(in, *out, nullptr);
    }
    if (own_) out->refreshContactPoints();
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    if (manifold_ && own_) manifolds.push_back(manifold_);
  }

  struct CreateFunc : btCollisionAlgorithmCreateFunc {
    explicit CreateFunc(btConvexPenetrationDepthSolver* penetration) : penetration_(penetration) {}
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* a,
                                                   const btCollisionObjectWrapper* b) override {
      void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(TriangleContacts));
      return new (mem) TriangleContacts(ci, a, b, penetration_);
    }
    btConvexPenetrationDepthSolver* penetration_;
  };

private:
  btPersistentManifold* manifold_;
  bool own_ = false;
  btConvexPenetrationDepthSolver* penetration_;
};

} // namespace

FaceContacts::FaceContacts(btCollisionDispatcher& dispatcher)
    : triangles_(std::make_unique<TriangleContacts::CreateFunc>(&penetration_)) {
  for (int convex : {BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE})
    dispatcher.registerCollisionCreateFunc(convex, TRIANGLE_SHAPE_PROXYTYPE, triangles_.get());
}

FaceContacts::~FaceContacts() = default;

void withFaces(btCollisionShape& shape) {
  if (shape.isPolyhedral()) static_cast<btPolyhedralConvexShape&>(shape).initializePolyhedralFeatures();
}

} // namespace adarpg::sim
