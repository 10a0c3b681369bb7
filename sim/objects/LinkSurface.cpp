#include "sim/objects/LinkSurface.h"
#include "core/common/Error.h"
#include "core/geometry/CloudNormals.h"
#include "sim/physics/MeshFile.h"
#include "sim/physics/UrdfGeometry.h"
#include "sim/physics/UrdfPose.h"

#include <QFile>
#include <QFileInfo>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

namespace adarpg::sim {
namespace {

urdf::ModelInterfaceSharedPtr parseFile(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) throw Error("object", "cannot read the URDF file '" + path + "'");
  const auto model = urdf::parseURDF(withCompleteJointLimits(f.readAll().toStdString()));
  if (!model || !model->getRoot()) throw Error("object", "'" + path + "' is not a valid URDF document");
  return model;
}

/// The link's pose in the root link's frame with every joint at 0.
Eigen::Isometry3d restPose(const urdf::ModelInterface& model, urdf::LinkConstSharedPtr link) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int depth = 0; link && link->parent_joint && depth < 10000; ++depth) {
    T = toEigen(link->parent_joint->parent_to_joint_origin_transform) * T;
    link = model.getLink(link->parent_joint->parent_link_name);
  }
  return T;
}

struct Triangle {
  Eigen::Vector3f a, b, c, n;
  float area;
};

} // namespace

std::vector<UrdfLinkInfo> urdfLinks(const std::string& path) {
  const auto model = parseFile(path);
  std::vector<UrdfLinkInfo> out;
  std::vector<urdf::LinkConstSharedPtr> open{model->getRoot()};
  while (!open.empty() && out.size() < 100000) {
    const auto link = open.front();
    open.erase(open.begin());
    UrdfLinkInfo info;
    info.name = link->name;
    if (link->parent_joint) info.parent = link->parent_joint->parent_link_name;
    for (const auto& v : link->visual_array)
      if (v && v->geometry && v->geometry->type == urdf::Geometry::MESH) ++info.meshes;
    out.push_back(info);
    for (const auto& c : link->child_links) open.push_back(c);
  }
  return out;
}

PartCloud sampleUrdfLink(const std::string& path, const std::string& linkName, const LinkSampling& s) {
  const auto model = parseFile(path);
  const auto link = model->getLink(linkName);
  if (!link) throw Error("object", "'" + path + "' has no link '" + linkName + "'");
  const std::string dir = QFileInfo(QString::fromStdString(path)).absolutePath().toStdString();
  const Eigen::Isometry3d T = restPose(*model, link);
  std::vector<Triangle> tris;
  double total = 0;
  for (const auto& v : link->visual_array) {
    if (!v || !v->geometry || v->geometry->type != urdf::Geometry::MESH) continue;
    const auto shape = shapeOf(v->geometry, dir, "link '" + linkName + "' visual");
    if (!shape || !shape->mesh) continue;
    const Eigen::Affine3f M = Eigen::Scaling(s.scale) * (T * toEigen(v->origin)).cast<float>();
    const Eigen::Vector3f scale = shape->size.cast<float>();
    const auto& mesh = *shape->mesh;
    for (const auto& t : mesh.triangles) {
      Triangle tr;
      tr.a = M * mesh.vertices[t[0]].cwiseProduct(scale);
      tr.b = M * mesh.vertices[t[1]].cwiseProduct(scale);
      tr.c = M * mesh.vertices[t[2]].cwiseProduct(scale);
      const Eigen::Vector3f cr = (tr.b - tr.a).cross(tr.c - tr.a);
      tr.area = 0.5f * cr.norm();
      if (!(tr.area > 0)) continue;
      tr.n = cr.normalized();
      total += tr.area;
      tris.push_back(tr);
    }
  }
  if (tris.empty()) throw Error("object", "link '" + linkName + "' of '" + path + "' has no mesh to sample");

  std::mt19937_64 g(s.seed);
  std::vector<double> cumulative(tris.size());
  double acc = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) cumulative[i] = acc += tris[i].area;
  std::uniform_real_distribution<double> pick(0, total);
  std::uniform_real_distribution<float> u01(0, 1);
  auto sample = [&](std::size_t count, std::vector<Eigen::Vector3f>& p, std::vector<Eigen::Vector3f>& n) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), pick(g)) -
                                        cumulative.begin());
      const Triangle& t = tris[std::min(i, tris.size() - 1)];
      float r1 = u01(g), r2 = u01(g);
      if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
      p.push_back(t.a + r1 * (t.b - t.a) + r2 * (t.c - t.a));
      n.push_back(t.n);
    }
  };

  PartCloud out;
  if (!s.singleView) {
    sample(s.points, out.points, out.normals);
    return out;
  }
  // One view: a camera at a random direction above the horizon, far enough that the part fills
  // a fraction of the image; the nearest sample per pixel is what a depth camera sees.
  Eigen::AlignedBox3f bounds;
  for (const auto& t : tris) bounds.extend(t.a), bounds.extend(t.b), bounds.extend(t.c);
  const Eigen::Vector3f centre = bounds.center();
  const float size = std::max(bounds.sizes().norm(), 0.01f);
  const float dist = std::max(0.4f, 4 * size);
  const float az = u01(g) * 2 * float(M_PI), el = (10 + 45 * u01(g)) * float(M_PI) / 180;
  const Eigen::Vector3f eye = centre + dist * Eigen::Vector3f(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                                              std::sin(el));
  const float pixel = dist / s.focalPixels;
  const std::size_t count = std::size_t(std::clamp(3.0 * total / double(pixel * pixel), 4000.0, 250000.0));
  std::vector<Eigen::Vector3f> p, n;
  sample(count, p, n);
  const Eigen::Vector3f z = (centre - eye).normalized();
  Eigen::Vector3f x = z.cross(Eigen::Vector3f::UnitZ());
  if (x.norm() < 1e-3f) x = z.cross(Eigen::Vector3f::UnitX());
  x.normalize();
  const Eigen::Vector3f y = z.cross(x);
  std::unordered_map<std::int64_t, std::pair<float, std::size_t>> zbuf;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3f c = p[i] - eye;
    const float depth = c.dot(z);
    if (depth <= 0.01f) continue;
    const auto pu = std::int64_t(std::floor(s.focalPixels * c.dot(x) / depth));
    const auto pv = std::int64_t(std::floor(s.focalPixels * c.dot(y) / depth));
    const std::int64_t key = (pu + (1 << 20)) * (std::int64_t(1) << 22) + (pv + (1 << 20));
    auto it = zbuf.find(key);
    if (it == zbuf.end() || depth < it->second.first) zbuf[key] = {depth, i};
  }
  std::vector<std::pair<std::int64_t, std::size_t>> hits;
  for (const auto& [key, val] : zbuf) hits.push_back({key, val.second});
  std::sort(hits.begin(), hits.end()); // a reproducible order
  for (const auto& h : hits) out.points.push_back(p[h.second]);
  out.viewpoint = eye;
  estimateNormals(out);
  return out;
}

} // namespace adarpg::sim
