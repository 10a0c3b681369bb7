#include "sim/physics/CollisionShapes.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <cmath>
#include <vector>

namespace adarpg::sim {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

/// Largest number of vertices a mesh's collision hull keeps: contact queries cost grows with it.
constexpr int kMaxHullPoints = 64;

/// A box shape when the mesh is an axis-aligned box (its vertices all on the corners of their
/// bounding box): exact, and boxes get Bullet's multi-point box contacts.
std::unique_ptr<btCollisionShape> boxOf(const std::vector<double>& coords) {
  Eigen::AlignedBox3d b;
  for (std::size_t i = 0; i + 2 < coords.size(); i += 3)
    b.extend(Eigen::Vector3d(coords[i], coords[i + 1], coords[i + 2]));
  const double tol = 1e-6 + 1e-4 * b.sizes().maxCoeff();
  if (!b.center().isZero(tol) || b.sizes().minCoeff() <= 2 * tol) return nullptr;
  for (std::size_t i = 0; i + 2 < coords.size(); i += 3)
    for (int k = 0; k < 3; ++k)
      if (std::abs(std::abs(coords[i + k]) - b.max()[k]) > tol) return nullptr;
  return std::make_unique<btBoxShape>(bt(b.max()));
}

/// The collision shape of a scaled mesh: a box when it is one, otherwise its convex hull with
/// the faces moved in by the collision margin (which Bullet adds back outside, so contacts lie
/// on the mesh's own hull), reduced to at most about kMaxHullPoints vertices.
std::unique_ptr<btCollisionShape> hullOf(const TriangleMesh& mesh, const Eigen::Vector3d& scale) {
  std::vector<double> coords;
  coords.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) coords.push_back(double(v[k]) * scale[k]);
  if (auto box = boxOf(coords)) return box;
  btConvexHullComputer computer;
  computer.compute(coords.data(), int(3 * sizeof(double)), int(mesh.vertices.size()), kShapeMargin, btScalar(0.5));
  auto hull = std::make_unique<btConvexHullShape>();
  hull->setMargin(kShapeMargin); // before the bounding box is cached
  for (int i = 0; i < computer.vertices.size(); ++i) hull->addPoint(computer.vertices[i], false);
  hull->recalcLocalAabb();
  if (hull->getNumPoints() <= kMaxHullPoints) return hull;
  btShapeHull reduced(hull.get());
  reduced.buildHull(0);
  auto small = std::make_unique<btConvexHullShape>();
  small->setMargin(kShapeMargin);
  for (int i = 0; i < reduced.numVertices(); ++i) small->addPoint(reduced.getVertexPointer()[i], false);
  small->recalcLocalAabb();
  return small;
}

} // namespace

std::unique_ptr<btCollisionShape> collisionShapeOf(const VisualShape& p) {
  switch (p.kind) {
  case VisualShape::Kind::Box: return std::make_unique<btBoxShape>(bt(p.size / 2));
  case VisualShape::Kind::Cylinder: {
    // A 32-sided prism: convex-hull contacts stay reliable where Bullet's implicit
    // cylinder let thin finger pads sink into small caps.
    auto hull = std::make_unique<btConvexHullShape>();
    for (int k = 0; k < 32; ++k) {
      const double a = 2 * M_PI * k / 32;
      for (double z : {-p.size.y() / 2, p.size.y() / 2})
        hull->addPoint(btVector3(btScalar(p.size.x() * std::cos(a)), btScalar(p.size.x() * std::sin(a)), btScalar(z)),
                       false);
    }
    hull->recalcLocalAabb();
    return hull;
  }
  case VisualShape::Kind::Sphere: return std::make_unique<btSphereShape>(btScalar(p.size.x()));
  case VisualShape::Kind::Mesh: return hullOf(*p.mesh, p.size);
  }
  return nullptr;
}

} // namespace adarpg::sim
