#include "sim/physics/CollisionShapes.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btScaledBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <vector>

namespace adarpg::sim {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

/// Largest number of vertices a mesh's collision hull keeps: contact queries cost grows with it.
constexpr int kMaxHullPoints = 64;
/// Meshes with more vertices get their hull from extreme points (extremePoints()).
constexpr std::size_t kHullExactVertices = 4096;
constexpr int kHullDirections = 2048;

/// The bounding box of coordinates given as x, y, z triples.
Eigen::AlignedBox3d boundsOf(const std::vector<double>& coords) {
  Eigen::AlignedBox3d b;
  for (std::size_t i = 0; i + 2 < coords.size(); i += 3)
    b.extend(Eigen::Vector3d(coords[i], coords[i + 1], coords[i + 2]));
  return b;
}

/// How near a coordinate must lie to a face of its bounding box `b` to be on it.
double boxTolerance(const Eigen::AlignedBox3d& b) { return 1e-6 + 1e-4 * b.sizes().maxCoeff(); }

/// Whether the mesh's vertices all lie on the corners of their bounding box `b` (a box, wherever
/// it stands in its own frame, or an open one: computeHull checks its faces are all there).
bool isBox(const std::vector<double>& coords, const Eigen::AlignedBox3d& b) {
  const double tol = boxTolerance(b);
  if (b.sizes().minCoeff() <= 2 * tol) return false;
  for (std::size_t i = 0; i + 2 < coords.size(); i += 3)
    for (int k = 0; k < 3; ++k)
      if (std::abs(coords[i + k] - b.min()[k]) > tol && std::abs(coords[i + k] - b.max()[k]) > tol) return false;
  return true;
}

/// What a scaled mesh collides as, worked out once: PartNet-Mobility names every mesh twice
/// (visual and collision) and a benchmark builds the same object for every seed, and the hull
/// of a large mesh takes far longer than reading it.
struct Hull {
  bool box = false;         ///< a box centred on the mesh's frame: collides as Bullet's box
  bool boxAnywhere = false; ///< a box wherever it stands: convex, so its hull is exact
  btVector3 halfExtents{0, 0, 0};
  std::vector<btVector3> points; ///< the hull's vertices, on the mesh's own faces
  double volume = 0;             ///< of the hull (m^3)
};

/// Volume of the hull computer's polyhedron, by fanning each face from its first vertex.
double hullVolume(const btConvexHullComputer& c) {
  double volume = 0;
  for (int f = 0; f < c.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &c.edges[c.faces[f]];
    const btVector3 a = c.vertices[first->getSourceVertex()];
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
         e->getTargetVertex() != first->getSourceVertex(); e = e->getNextEdgeOfFace())
      volume += double(a.dot(c.vertices[e->getSourceVertex()].cross(c.vertices[e->getTargetVertex()]))) / 6.0;
  }
  return std::abs(volume);
}

/// The vertices a large mesh's hull is computed from: those farthest along kHullDirections
/// directions spread evenly over the sphere (a Fibonacci lattice). The hull of a 100,000-vertex
/// scan has about as many vertices, for a collider that keeps at most kMaxHullPoints of them;
/// these extreme points' hull is inside the exact one and within a fraction of a percent of
/// its volume.
std::vector<double> extremePoints(const std::vector<double>& coords) {
  const std::size_t n = coords.size() / 3;
  // The vertices as three float arrays, and the directions eight at a time, so that one pass
  // over the vertices serves eight directions and the compiler keeps the eight running maxima
  // in vector registers (2,048 directions over 100,000 vertices took a fifth of a second as
  // one double-precision pass per direction). Floats only choose the vertex; its coordinates
  // are kept as they were.
  std::vector<float> xs(n), ys(n), zs(n);
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = float(coords[3 * i]);
    ys[i] = float(coords[3 * i + 1]);
    zs[i] = float(coords[3 * i + 2]);
  }
  constexpr int kBlock = 8;
  static_assert(kHullDirections % kBlock == 0, "directions come in blocks");
  std::vector<char> keep(n, 0);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int d0 = 0; d0 < kHullDirections; d0 += kBlock) {
    float dx[kBlock], dy[kBlock], dz[kBlock], best[kBlock];
    std::uint32_t at[kBlock];
    for (int k = 0; k < kBlock; ++k) {
      const int d = d0 + k;
      const double z = 1.0 - (2.0 * d + 1.0) / kHullDirections, r = std::sqrt(1.0 - z * z);
      dx[k] = float(r * std::cos(golden * d));
      dy[k] = float(r * std::sin(golden * d));
      dz[k] = float(z);
      best[k] = -std::numeric_limits<float>::infinity();
      at[k] = 0;
    }
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < kBlock; ++k) {
        const float dot = dx[k] * xs[i] + dy[k] * ys[i] + dz[k] * zs[i];
        const bool better = dot > best[k];
        best[k] = better ? dot : best[k];
        at[k] = better ? std::uint32_t(i) : at[k];
      }
    for (int k = 0; k < kBlock; ++k) keep[at[k]] = 1;
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i])
      out.insert(out.end(), coords.begin() + std::ptrdiff_t(3 * i), coords.begin() + std::ptrdiff_t(3 * i + 3));
  return out;
}

Hull computeHull(const TriangleMesh& mesh, const Eigen::Vector3d& scale) {
  Hull h;
  std::vector<double> coords;
  coords.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) coords.push_back(double(v[k]) * scale[k]);
  if (mesh.vertices.size() > kHullExactVertices) coords = extremePoints(coords);
  const Eigen::AlignedBox3d corners = boundsOf(coords);
  if (isBox(coords, corners)) { // and closed: its triangles cover the box's faces once
    Eigen::AlignedBox3d b = mesh.bounds(scale);
    double area = 0;
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>().cwiseProduct(scale),
                            u = mesh.vertices[t[1]].cast<double>().cwiseProduct(scale) - a,
                            v = mesh.vertices[t[2]].cast<double>().cwiseProduct(scale) - a;
      area += 0.5 * u.cross(v).norm();
    }
    const Eigen::Vector3d d = b.sizes();
    const double faces = 2 * (d.x() * d.y() + d.y() * d.z() + d.z() * d.x());
    h.boxAnywhere = std::abs(area - faces) < 0.01 * faces;
    // Centred on its frame, it collides as Bullet's box: exact, with multi-point box contacts.
    if (corners.center().isZero(boxTolerance(corners))) {
      const btBoxShape box(bt(corners.max()));
      h.box = true;
      h.halfExtents = box.getHalfExtentsWithMargin();
      h.volume = 8.0 * double(h.halfExtents.x()) * double(h.halfExtents.y()) * double(h.halfExtents.z());
      return h;
    }
  }
  btConvexHullComputer computer;
  computer.compute(coords.data(), int(3 * sizeof(double)), int(coords.size() / 3), 0, 0);
  h.volume = hullVolume(computer);
  btConvexHullShape hull;
  hull.setMargin(0); // the reduction below keeps the points it finds along directions, not beyond
  for (int i = 0; i < computer.vertices.size(); ++i) hull.addPoint(computer.vertices[i], false);
  hull.recalcLocalAabb();
  if (hull.getNumPoints() <= kMaxHullPoints) {
    for (int i = 0; i < hull.getNumPoints(); ++i) h.points.push_back(hull.getUnscaledPoints()[i]);
    return h;
  }
  btShapeHull reduced(&hull);
  reduced.buildHull(0);
  for (int i = 0; i < reduced.numVertices(); ++i) h.points.push_back(reduced.getVertexPointer()[i]);
  return h;
}

/// The hull of `mesh` at `scale`, computed at its first use. Meshes are shared by the file
/// cache, so their address names them while someone holds them (the weak pointer checks it).
std::shared_ptr<const Hull> hullFor(const std::shared_ptr<const TriangleMesh>& mesh, const Eigen::Vector3d& scale) {
  struct Entry {
    std::weak_ptr<const TriangleMesh> mesh;
    Eigen::Vector3d scale;
    std::shared_ptr<const Hull> hull;
  };
  static std::mutex mutex;
  static std::multimap<const TriangleMesh*, Entry> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto [lo, hi] = cache.equal_range(mesh.get());
    for (auto it = lo; it != hi;) {
      if (it->second.mesh.expired()) {
        it = cache.erase(it);
        continue;
      }
      if (it->second.scale == scale) return it->second.hull;
      ++it;
    }
  }
  auto hull = std::make_shared<const Hull>(computeHull(*mesh, scale));
  std::lock_guard<std::mutex> lock(mutex);
  cache.insert({mesh.get(), Entry{mesh, scale, hull}});
  return hull;
}

/// The collision shape of a scaled mesh: a box when it is one, otherwise its convex hull,
/// reduced to at most about kMaxHullPoints vertices. Contacts with other polyhedra and with
/// triangles lie on its faces (FaceContacts.h); only a sphere meets it a margin beyond them.
std::unique_ptr<btCollisionShape> hullOf(const std::shared_ptr<const TriangleMesh>& mesh, const Eigen::Vector3d& scale) {
  const auto h = hullFor(mesh, scale);
  if (h->box) return std::make_unique<btBoxShape>(h->halfExtents);
  auto shape = std::make_unique<btConvexHullShape>();
  shape->setMargin(kShapeMargin); // before the bounding box is cached
  for (const auto& p : h->points) shape->addPoint(p, false);
  shape->recalcLocalAabb();
  return shape;
}

/// A mesh's triangles as Bullet's bounding-volume tree over the mesh's own arrays, built once per
/// mesh and shared by every scale and use (it keeps the mesh alive).
struct Triangles {
  std::shared_ptr<const TriangleMesh> mesh;
  btTriangleIndexVertexArray arrays;
  std::unique_ptr<btBvhTriangleMeshShape> tree;
};

std::shared_ptr<Triangles> trianglesFor(const std::shared_ptr<const TriangleMesh>& mesh) {
  static std::mutex mutex;
  static std::map<const TriangleMesh*, std::weak_ptr<Triangles>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  for (auto it = cache.begin(); it != cache.end();) it = it->second.expired() ? cache.erase(it) : std::next(it);
  if (auto found = cache.find(mesh.get()); found != cache.end())
    if (auto t = found->second.lock(); t && t->mesh == mesh) return t;
  auto t = std::make_shared<Triangles>();
  t->mesh = mesh;
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(btScalar), "the mesh's vertices are Bullet's scalars");
  btIndexedMesh m;
  m.m_numTriangles = int(mesh->triangles.size());
  m.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(mesh->triangles.data());
  m.m_triangleIndexStride = int(sizeof(mesh->triangles[0]));
  m.m_numVertices = int(mesh->vertices.size());
  m.m_vertexBase = reinterpret_cast<const unsigned char*>(mesh->vertices.data());
  m.m_vertexStride = int(sizeof(mesh->vertices[0]));
  m.m_indexType = PHY_INTEGER;
  m.m_vertexType = PHY_FLOAT;
  t->arrays.addIndexedMesh(m, PHY_INTEGER);
  t->tree = std::make_unique<btBvhTriangleMeshShape>(&t->arrays, true);
  cache[mesh.get()] = t;
  return t;
}

/// A scaled use of a shared triangle tree, holding it while the shape lives.
class ScaledTriangles : public btScaledBvhTriangleMeshShape {
public:
  ScaledTriangles(std::shared_ptr<Triangles> t, const Eigen::Vector3d& scale)
      : btScaledBvhTriangleMeshShape(t->tree.get(), bt(scale)), triangles_(std::move(t)) {}

private:
  std::shared_ptr<Triangles> triangles_;
};

} // namespace

std::unique_ptr<btCollisionShape> stillCollisionShapeOf(const VisualShape& p) {
  if (p.kind == VisualShape::Kind::Mesh && p.mesh && !p.mesh->triangles.empty() &&
      !hullFor(p.mesh, p.size)->boxAnywhere) {
    auto shape = std::make_unique<ScaledTriangles>(trianglesFor(p.mesh), p.size);
    shape->setMargin(kShapeMargin);
    return shape;
  }
  return collisionShapeOf(p);
}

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
  case VisualShape::Kind::Mesh: return hullOf(p.mesh, p.size);
  }
  return nullptr;
}

double collisionVolume(const VisualShape& p) {
  switch (p.kind) {
  case VisualShape::Kind::Box: return p.size.prod();
  case VisualShape::Kind::Cylinder: return M_PI * p.size.x() * p.size.x() * p.size.y();
  case VisualShape::Kind::Sphere: return 4.0 / 3.0 * M_PI * std::pow(p.size.x(), 3);
  case VisualShape::Kind::Mesh: return p.mesh ? hullFor(p.mesh, p.size)->volume : 0.0;
  }
  return 0;
}

} // namespace adarpg::sim
