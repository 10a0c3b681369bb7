#pragma once
/// How the world finds contacts between convex shapes. Internal to sim/physics (it includes
/// Bullet).
///
/// Bullet's distance test (GJK) misjudges shapes a centimetre across by millimetres in single
/// precision where their sides meet: a finger sank into a bottle cap and met the neck inside it.
/// Between polyhedra (boxes, hulls), and between a polyhedron and a mesh's triangles, the world
/// therefore clips their faces against each other along their separating axis, which holds at
/// any size.
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>

#include <memory>

namespace adarpg::sim {

class FaceContacts {
public:
  /// Sets the rule for triangles on `dispatcher`, which must not collide once this is gone.
  explicit FaceContacts(btCollisionDispatcher& dispatcher);
  ~FaceContacts();
  FaceContacts(const FaceContacts&) = delete;
  FaceContacts& operator=(const FaceContacts&) = delete;

  /// Clips faces between polyhedra in the world that steps with `info`.
  static void apply(btDispatcherInfo& info) { info.m_enableSatConvex = true; }

private:
  btGjkEpaPenetrationDepthSolver penetration_;
  std::unique_ptr<btCollisionAlgorithmCreateFunc> triangles_;
};

/// Gives a polyhedral shape the faces and edges contacts are clipped with (its own vertices: a
/// box's with its margin, a hull's without); other shapes are left as they are.
void withFaces(btCollisionShape& shape);

} // namespace adarpg::sim
