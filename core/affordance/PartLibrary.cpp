#include "core/affordance/PartLibrary.h"
#include "core/affordance/Annotation.h"
#include "core/affordance/PartShapes.h"
#include "core/geometry/CloudNormals.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

namespace adarpg {
namespace {

using Vec = Eigen::Vector3f;
constexpr float kPi = 3.14159265f;

float uni(std::mt19937_64& g, float a, float b) { return std::uniform_real_distribution<float>(a, b)(g); }

/// Where the part is mounted: upright (surface up) or on a vertical face (surface toward
/// the horizontal), turned by a random yaw. A part on a vertical face is also rolled about
/// its surface normal by a random angle: a lever or bar may hang down (a window's lever),
/// stand upright or lie across (a door's lever).
Eigen::Isometry3f mountPose(const PartShape& s, std::mt19937_64& g) {
  Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
  Eigen::Matrix3f R = Eigen::AngleAxisf(uni(g, -kPi, kPi), Vec::UnitZ()).toRotationMatrix();
  if (s.facesFront)
    R = R * Eigen::AngleAxisf(kPi / 2, Vec::UnitY()).toRotationMatrix() *
        Eigen::AngleAxisf(uni(g, -kPi, kPi), Vec::UnitZ()).toRotationMatrix();
  T.linear() = R;
  T.translation() = Vec(uni(g, 0.4f, 0.6f), uni(g, -0.1f, 0.1f), uni(g, 0.05f, 0.4f));
  return T;
}

Eigen::AlignedBox3f buildBounds(const PartShape& s) {
  std::mt19937_64 g(12345);
  std::vector<Vec> p, n;
  sampleSurface(s.parts, 6000, g, p, n);
  Eigen::AlignedBox3f b;
  for (const auto& x : p) b.extend(x);
  return b;
}

/// Camera position: around the surface normal for front-mounted parts (from the front and
/// above), from above at any azimuth for upright ones.
Vec viewpoint(const PartShape& s, const Eigen::Isometry3f& T, const Vec& centre, std::mt19937_64& g) {
  float az, el;
  if (s.facesFront) {
    const Vec n = T.linear() * Vec::UnitZ();
    az = std::atan2(n.y(), n.x()) + uni(g, -1.0f, 1.0f);
    el = uni(g, 0.0f, 0.95f);
  } else {
    az = uni(g, -kPi, kPi);
    el = uni(g, 0.45f, 1.4f);
  }
  const float d = uni(g, 0.35f, 0.75f);
  return centre + d * Vec(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

struct Sampled {
  std::vector<Vec> points, normals;
  std::vector<std::uint8_t> isPart;
};

/// Visible side from `eye`: dense surface samples through a z-buffer (one point per pixel
/// of a camera with focal length `focal` pixels, so the pixel footprint grows with the
/// distance as in the simulator's camera), depth noise along the ray, dropout, optional
/// voxels, then normals estimated from the points (PCL), as an episode's part cloud has them.
Sampled depthView(const std::vector<PartPrimitive>& prims, std::size_t nPart, const Eigen::Isometry3f& T,
                  const Vec& eye, const Vec& target, float focal, float voxel, std::mt19937_64& g) {
  const float area = surfaceArea(prims);
  const float dist = (eye - target).norm();
  const float f = focal;
  const float pixel = dist / f; // metres at the part's distance
  const std::size_t count = std::size_t(std::clamp(3.0f * area / (pixel * pixel), 2000.0f, 250000.0f));
  std::vector<Vec> p, n;
  std::vector<int> prim;
  sampleSurface(prims, count, g, p, n, &prim);

  // Camera frame: z toward the target.
  const Vec z = (target - eye).normalized();
  Vec x = z.cross(Vec::UnitZ());
  if (x.norm() < 1e-3f) x = z.cross(Vec::UnitX());
  x.normalize();
  const Vec y = z.cross(x);
  std::unordered_map<std::int64_t, std::pair<float, std::size_t>> zbuf;
  std::vector<Vec> wp(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    wp[i] = T * p[i];
    const Vec c = wp[i] - eye;
    const float depth = c.dot(z);
    if (depth <= 0.01f) continue;
    const auto u = std::int64_t(std::floor(f * c.dot(x) / depth)), v = std::int64_t(std::floor(f * c.dot(y) / depth));
    const std::int64_t key = (u + (1 << 20)) * (std::int64_t(1) << 22) + (v + (1 << 20));
    auto it = zbuf.find(key);
    if (it == zbuf.end() || depth < it->second.first) zbuf[key] = {depth, i};
  }
  const float sigma = uni(g, 0.0f, 0.0015f), dropout = uni(g, 0.0f, 0.12f);
  std::normal_distribution<float> noise(0, 1);
  std::vector<std::pair<std::int64_t, std::size_t>> hits;
  for (const auto& [key, val] : zbuf) hits.push_back({key, val.second});
  std::sort(hits.begin(), hits.end()); // unordered_map order is not reproducible across builds
  pcl::PointCloud<pcl::PointXYZ>::Ptr part(new pcl::PointCloud<pcl::PointXYZ>),
      body(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& [key, i] : hits) {
    if (uni(g, 0, 1) < dropout) continue;
    Vec q = wp[i];
    q += sigma * noise(g) * (q - eye).normalized();
    (std::size_t(prim[i]) < nPart ? part : body)->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  Sampled out;
  for (auto* cloud : {&part, &body}) {
    pcl::PointCloud<pcl::PointXYZ> filtered;
    if (voxel > 0 && !(*cloud)->empty()) {
      pcl::VoxelGrid<pcl::PointXYZ> vg;
      vg.setInputCloud(*cloud);
      vg.setLeafSize(voxel, voxel, voxel);
      vg.filter(filtered);
    } else {
      filtered = **cloud;
    }
    // Normals as an episode's back-projection estimates them from the part's (or the
    // body's) own points, not the shapes' exact ones: the model reads them as input.
    PartCloud seen;
    seen.viewpoint = eye;
    for (const auto& pt : filtered) seen.points.emplace_back(pt.x, pt.y, pt.z);
    estimateNormals(seen);
    out.points.insert(out.points.end(), seen.points.begin(), seen.points.end());
    out.normals.insert(out.normals.end(), seen.normals.begin(), seen.normals.end());
    out.isPart.insert(out.isPart.end(), seen.points.size(), cloud == &part);
  }
  return out;
}

Sampled fullSurface(const std::vector<PartPrimitive>& prims, std::size_t nPart, const Eigen::Isometry3f& T,
                    std::mt19937_64& g) {
  std::vector<Vec> p, n;
  std::vector<int> prim;
  sampleSurface(prims, std::size_t(uni(g, 1500, 4000)), g, p, n, &prim);
  std::normal_distribution<float> noise(0, 1);
  const float sigma = uni(g, 0.0f, 0.001f);
  Sampled out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    out.points.push_back(T * p[i] + sigma * Vec(noise(g), noise(g), noise(g)));
    out.normals.push_back(T.linear() * n[i]);
    out.isPart.push_back(std::size_t(prim[i]) < nPart);
  }
  return out;
}

LabelledPart toPart(const PartShape& s, const Eigen::Isometry3f& T, const Eigen::AlignedBox3f& box, Sampled&& sm,
                    bool wholeObject, std::string source) {
  LabelledPart lp;
  lp.category = s.category;
  lp.kind = s.kind;
  lp.source = std::move(source);
  lp.cloud.points = std::move(sm.points);
  lp.cloud.normals = std::move(sm.normals);
  lp.box.pose = T;
  lp.box.local = box;
  lp.surface.normal = T.linear() * Vec::UnitZ();
  const Vec face(box.center().x(), box.center().y(), box.max().z());
  lp.surface.offset = lp.surface.normal.dot(T * face);
  if (lp.cloud.points.empty()) return lp;
  if (wholeObject) lp.partMask = std::move(sm.isPart);
  // A view that saw only the object body has nothing to label; the caller drops it.
  if (wholeObject && std::find(lp.partMask.begin(), lp.partMask.end(), std::uint8_t(1)) == lp.partMask.end()) return lp;
  annotateInPlace(lp);
  return lp;
}

std::size_t partPoints(const LabelledPart& lp) {
  if (lp.labels.empty()) return 0; // not annotated: nothing of the part was seen
  return lp.partMask.empty() ? lp.cloud.size()
                             : std::size_t(std::count(lp.partMask.begin(), lp.partMask.end(), std::uint8_t(1)));
}

} // namespace

int partLibrarySize() {
  int n = 0;
  for (const auto& c : trainingCategories()) n += c.count;
  return n;
}

std::vector<LabelledPart> generatePartLibrary(const PartLibraryOptions& o) {
  const std::vector<PartShape> shapes = makePartShapes(o.seed);
  std::vector<LabelledPart> out;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const PartShape& s = shapes[k];
    // One generator per part, so a part's samples do not depend on the others'.
    std::mt19937_64 g(o.seed * 1000003ull + k * 7919ull + (o.wholeObject ? 17 : 0));
    std::vector<PartPrimitive> prims = s.parts;
    if (o.wholeObject) prims.insert(prims.end(), s.body.begin(), s.body.end());
    const Eigen::AlignedBox3f box = buildBounds(s);
    const std::string base = "generated:seed=" + std::to_string(o.seed) + ":part=" + std::to_string(k);
    for (int v = 0; v < o.viewsPerPart; ++v) {
      const Eigen::Isometry3f T = mountPose(s, g);
      const Vec centre = T * box.center();
      const Vec eye = viewpoint(s, T, centre, g);
      LabelledPart lp = toPart(s, T, box,
                               depthView(prims, s.parts.size(), T, eye, centre, o.focalPixels, o.voxelSize, g),
                               o.wholeObject, base + ":view=" + std::to_string(v));
      lp.cloud.viewpoint = eye;
      if (partPoints(lp) >= 16)
        out.push_back(std::move(lp)); // a view that saw (almost) nothing of the part is no sample
    }
    for (int v = 0; v < o.fullPerPart; ++v) {
      const Eigen::Isometry3f T = mountPose(s, g);
      LabelledPart lp = toPart(s, T, box, fullSurface(prims, s.parts.size(), T, g), o.wholeObject,
                               base + ":full=" + std::to_string(v));
      // No camera took a full surface; it gets a viewpoint drawn as the views' are, where an
      // operator would stand to use the part, so that it reaches the model in their frame.
      lp.cloud.viewpoint = viewpoint(s, T, T * box.center(), g);
      if (partPoints(lp) >= 16) out.push_back(std::move(lp));
    }
  }
  return out;
}

} // namespace adarpg
