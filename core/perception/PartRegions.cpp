#include "core/perception/PartRegions.h"
#include "core/common/Error.h"
#include "core/perception/PartRegionSteps.h"

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace adarpg::regions {
namespace {

PixelGeometry liftPixels(const Frame& f) {
  const std::size_t n = std::size_t(f.width) * f.height;
  PixelGeometry g;
  g.cam.assign(n, Eigen::Vector3f::Zero());
  g.world.assign(n, Eigen::Vector3f::Zero());
  g.normal.assign(n, Eigen::Vector3f::Zero());
  g.valid.assign(n, 0);
  const Eigen::Matrix3f R = f.T_world_cam.linear().cast<float>();
  const Eigen::Vector3f t = f.T_world_cam.translation().cast<float>();
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      const float d = f.depth[i];
      if (!std::isfinite(d) || d <= 0) continue;
      Eigen::Vector3f p(float((u + 0.5 - f.K.cx) / f.K.fx) * d, float((v + 0.5 - f.K.cy) / f.K.fy) * d, d);
      g.cam[i] = p;
      g.world[i] = R * p + t;
      g.valid[i] = 1;
    }
  // Normals from central differences; a neighbour across a depth jump leaves the normal unset.
  for (int v = 1; v + 1 < f.height; ++v)
    for (int u = 1; u + 1 < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (!g.valid[i]) continue;
      const std::size_t l = i - 1, r = i + 1, up = i - f.width, dn = i + f.width;
      if (!g.valid[l] || !g.valid[r] || !g.valid[up] || !g.valid[dn]) continue;
      const Eigen::Vector3f dx = g.cam[r] - g.cam[l], dy = g.cam[dn] - g.cam[up];
      const float lim = 0.02f * g.cam[i].z();
      if (dx.norm() > lim || dy.norm() > lim) continue;
      Eigen::Vector3f nrm = dy.cross(dx);
      if (nrm.norm() < 1e-12f) continue;
      nrm.normalize();
      if (nrm.dot(g.cam[i]) > 0) nrm = -nrm; // toward the camera
      g.normal[i] = nrm;
    }
  return g;
}

/// The connected stretch of above-table pixels nearest the image centre, where the camera aims,
/// less the robot's own body (the frame's self-filter). The stretch is connected through the
/// robot, so an arm in front of the object does not cut it in two.
std::vector<std::uint8_t> isolateObject(const Frame& f, const PixelGeometry& g, float clearance) {
  const bool self = f.selfMask.size() == std::size_t(f.width) * f.height;
  cv::Mat fg(f.height, f.width, CV_8U, cv::Scalar(0));
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (g.valid[i] && g.world[i].z() > clearance) fg.at<std::uint8_t>(v, u) = 1;
    }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(fg, labels, stats, centroids, 8, CV_32S);
  int best = -1;
  double bestScore = 0;
  const double cx = f.width / 2.0, cy = f.height / 2.0;
  for (int c = 1; c < n; ++c) {
    const double area = stats.at<int>(c, cv::CC_STAT_AREA);
    if (area < 30) continue;
    const double d = std::hypot(centroids.at<double>(c, 0) - cx, centroids.at<double>(c, 1) - cy);
    const double score = area / (1.0 + std::pow(d / (0.15 * f.width), 2));
    if (score > bestScore) bestScore = score, best = c;
  }
  std::vector<std::uint8_t> obj(std::size_t(f.width) * f.height, 0);
  if (best < 0) return obj;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (labels.at<int>(v, u) == best && !(self && f.selfMask[i])) obj[i] = 1;
    }
  return obj;
}

/// Mean and principal axes (eigenvalues ascending) of a point set.
struct PrincipalAxes {
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> axes;
};
PrincipalAxes principalAxes(const std::vector<Eigen::Vector3f>& P) {
  PrincipalAxes a;
  for (const auto& p : P) a.mean += p;
  a.mean /= float(std::max<std::size_t>(1, P.size()));
  Eigen::Matrix3f C = Eigen::Matrix3f::Zero();
  for (const auto& p : P) C += (p - a.mean) * (p - a.mean).transpose();
  a.axes.compute(C / float(std::max<std::size_t>(1, P.size())));
  return a;
}

constexpr float kAssemblyStandoff = 0.01f; // a region this far out of its host may have pieces
constexpr float kAssemblyReach = 0.10f;    // ... and not farther out (then it is a part of its own)
constexpr float kPieceStandoff = 0.0015f;  // a piece stands at least this far out of that host (a 4 mm rose
                                           // seen partly by its rim: a median of about 2 mm), no
                                           // farther than the region, between it and the surface
constexpr float kPieceExtent = 0.12f;      // and is small, no larger than the region itself
constexpr int kTouchReach = 2;             // pieces this many pixels apart touch
constexpr float kPieceGrey = 0.25f;        // and of its finish: both grey (saturation below this)...
constexpr float kPieceChromaDeg = 3.f;     // ... or of one hue

constexpr float kPieceNearer = 3.f; // ... or, small and shaded, this many times nearer its hue than the surface's

/// Whether piece `b` is of the finish of part `a` mounted on a surface of colour `host`. A small
/// piece in the part's shadow (a handle's post, where it meets the door) is darker and its mean
/// takes some of the surface's colour from its edge pixels: it is of the part's finish still
/// when its hue is much nearer the part's than the surface's.
bool sameFinish(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& host) {
  if (saturation(a) < kPieceGrey && saturation(b) < kPieceGrey) return true;
  const float toPart = chromaAngle(a, b, 1.f, 1.f) * 180.f / float(M_PI);
  return toPart <= kPieceChromaDeg || kPieceNearer * toPart <= chromaAngle(host, b, 1.f, 1.f) * 180.f / float(M_PI);
}

/// A region's standoff: the median distance of its points in front of the plane of the
/// larger neighbour that surrounds it most (within a few pixels of its outline), toward the camera.
/// A handle on a door stands 2-6 cm in front of the door; a face of the door itself, or a
/// strip along its edge, stands at about zero or behind its neighbour.
/// `points`: each region's world points, as step 3 of proposePartRegions gathered them.
void measureStandoff(const Frame& f, const PixelGeometry& g, const std::vector<std::vector<Eigen::Vector3f>>& points,
                     PartRegionMap& out) {
  constexpr int kRing = 4;
  const int nr = int(out.regions.size());
  const Eigen::Vector3f eye = f.T_world_cam.translation().cast<float>();
  // Which regions touch, or nearly: within kTouchReach pixels (the seam between a handle's bar
  // and its post can be a line of the surface behind, handed to it as edge pixels).
  std::vector<std::vector<std::uint8_t>> touches(static_cast<std::size_t>(nr),
                                                 std::vector<std::uint8_t>(std::size_t(nr), 0));
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const int l = out.label[std::size_t(v) * f.width + u];
      if (l < 0) continue;
      for (int dv = 0; dv <= kTouchReach; ++dv)
        for (int du = -kTouchReach; du <= kTouchReach; ++du) {
          if ((dv == 0 && du <= 0) || u + du < 0 || u + du >= f.width || v + dv >= f.height) continue;
          const int m = out.label[std::size_t(v + dv) * f.width + u + du];
          if (m >= 0 && m != l) touches[std::size_t(l)][std::size_t(m)] = touches[std::size_t(m)][std::size_t(l)] = 1;
        }
    }
  // Median signed distance of a region's points in front of a plane.
  auto medianAbove = [&](int region, const Eigen::Vector3f& c, const Eigen::Vector3f& nrm) {
    const auto& P = points[std::size_t(region)];
    std::vector<float> d(P.size());
    for (std::size_t k = 0; k < P.size(); ++k) d[k] = nrm.dot(P[k] - c);
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d.empty() ? 0.f : d[d.size() / 2];
  };
  for (auto& R : out.regions) {
    R.assembly = {R.id};
    const int u0 = std::max(0, R.x0 - kRing), v0 = std::max(0, R.y0 - kRing);
    const int u1 = std::min(f.width, R.x1 + kRing), v1 = std::min(f.height, R.y1 + kRing);
    cv::Mat inside(v1 - v0, u1 - u0, CV_8U, cv::Scalar(0));
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u)
        if (out.label[std::size_t(v) * f.width + u] == R.id) inside.at<std::uint8_t>(v - v0, u - u0) = 1;
    cv::Mat ring;
    cv::dilate(inside, ring, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * kRing + 1, 2 * kRing + 1)));
    std::vector<std::size_t> count(std::size_t(nr), 0);
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u) {
        const int l = out.label[std::size_t(v) * f.width + u];
        // A part is mounted on something larger than itself (a knob's base plate is no host).
        if (ring.at<std::uint8_t>(v - v0, u - u0) && l >= 0 && l != R.id &&
            out.regions[std::size_t(l)].pixels > R.pixels)
          ++count[std::size_t(l)];
      }
    const auto host = std::max_element(count.begin(), count.end());
    if (host == count.end() || *host < 10) continue;
    const int hostId = int(host - count.begin());
    std::vector<Eigen::Vector3f> hostPts;
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u) {
        const std::size_t i = std::size_t(v) * f.width + u;
        if (out.label[i] == hostId && ring.at<std::uint8_t>(v - v0, u - u0)) hostPts.push_back(g.world[i]);
      }
    const PrincipalAxes plane = principalAxes(hostPts);
    const Eigen::Vector3f c = plane.mean;
    if (plane.axes.eigenvalues()(1) * float(hostPts.size()) < 1e-10f)
      continue; // the ring is a line: no plane to stand on
    Eigen::Vector3f nrm = plane.axes.eigenvectors().col(0);
    if (nrm.dot(eye - c) < 0) nrm = -nrm; // toward the camera
    R.standoff = medianAbove(R.id, c, nrm);
    R.host = hostId;
    if (R.standoff < kAssemblyStandoff || R.standoff > kAssemblyReach || R.id == out.bodyRegion) continue;
    // The assembly: small pieces touching it that stand in front of the same surface.
    std::vector<std::uint8_t> in(std::size_t(nr), 0);
    in[std::size_t(R.id)] = 1;
    for (std::size_t k = 0; k < R.assembly.size(); ++k)
      for (int o = 0; o < nr; ++o) {
        const PartRegion& O = out.regions[std::size_t(o)];
        if (in[std::size_t(o)] || !touches[std::size_t(R.assembly[k])][std::size_t(o)] || o == hostId ||
            o == out.bodyRegion || O.extent > kPieceExtent || O.pixels > R.pixels ||
            !sameFinish(R.meanRgb, O.meanRgb, out.regions[std::size_t(hostId)].meanRgb))
          continue;
        const float above = medianAbove(o, c, nrm);
        if (above < kPieceStandoff || above > R.standoff + kPieceStandoff) continue;
        in[std::size_t(o)] = 1;
        R.assembly.push_back(o);
      }
  }
}

/// Step 3: one region per group of facets, numbered in pixel order.
void labelRegions(const Facets& facets, UnionFind& uf, PartRegionMap& out) {
  const std::vector<int>& facetOf = facets.facetOf;
  const std::size_t n = facetOf.size();
  std::map<int, int> regionOf;
  for (std::size_t i = 0; i < n; ++i) {
    if (facetOf[i] < 0) continue;
    const int root = uf.find(facetOf[i]);
    auto it = regionOf.find(root);
    if (it == regionOf.end()) it = regionOf.emplace(root, int(regionOf.size())).first;
    out.label[i] = it->second;
  }
  const int nr = int(regionOf.size());
  out.regions.resize(std::size_t(nr));
}

/// The regions' pixel boxes, colours, heights and shapes, and the object's top and radius.
/// Returns each region's world points.
std::vector<std::vector<Eigen::Vector3f>> measureRegions(const Frame& f, const PixelGeometry& g, PartRegionMap& out) {
  const int nr = int(out.regions.size());
  std::vector<std::vector<Eigen::Vector3f>> pts(static_cast<std::size_t>(nr));
  Eigen::Vector2f axis = Eigen::Vector2f::Zero();
  std::size_t objPixels = 0;
  for (int r = 0; r < nr; ++r) {
    auto& R = out.regions[std::size_t(r)];
    R.id = r;
    R.x0 = f.width, R.y0 = f.height, R.x1 = 0, R.y1 = 0;
  }
  out.objectZMax = 0;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      const int r = out.label[i];
      if (r < 0) continue;
      auto& R = out.regions[std::size_t(r)];
      ++R.pixels;
      R.x0 = std::min(R.x0, u), R.y0 = std::min(R.y0, v), R.x1 = std::max(R.x1, u + 1), R.y1 = std::max(R.y1, v + 1);
      R.meanRgb += rgbAt(f, i);
      pts[std::size_t(r)].push_back(g.world[i]);
      axis += g.world[i].head<2>();
      ++objPixels;
      out.objectZMax = std::max(out.objectZMax, g.world[i].z());
    }
  axis /= float(std::max<std::size_t>(1, objPixels));
  std::size_t biggest = 0;
  for (int r = 0; r < nr; ++r) {
    auto& R = out.regions[std::size_t(r)];
    auto& P = pts[std::size_t(r)];
    R.meanRgb /= float(R.pixels);
    const PrincipalAxes pa = principalAxes(P);
    const Eigen::Vector3f& c = pa.mean;
    R.centroid = c;
    std::vector<float> z(P.size());
    for (std::size_t k = 0; k < P.size(); ++k) z[k] = P[k].z();
    std::sort(z.begin(), z.end());
    R.zMin = z.front(), R.zMax = z.back(), R.zMedian = z[z.size() / 2], R.zTop = z[(z.size() * 95) / 100];
    R.zLow = z[z.size() / 100];
    const auto& es = pa.axes;
    const Eigen::Vector3f ev = es.eigenvalues().cwiseMax(0.f); // ascending
    // A uniform bar of length L has variance L^2 / 12 along it.
    R.extent = std::sqrt(12.f * ev(2));
    R.elongation = std::sqrt(ev(2) / std::max(ev(1), 1e-10f));
    R.verticality = std::abs(es.eigenvectors().col(2).z());
    R.flatness = std::sqrt(ev(0) / std::max(ev(1), 1e-10f));
    R.normal = es.eigenvectors().col(0);
    R.radial = (c.head<2>() - axis).norm();
    for (const auto& p : P) out.objectRadius = std::max(out.objectRadius, (p.head<2>() - axis).norm());
    if (R.pixels > biggest) biggest = R.pixels, out.bodyRegion = r;
  }
  return pts;
}

} // namespace
} // namespace adarpg::regions

namespace adarpg {

PartRegionMap proposePartRegions(const Frame& f, const PartRegionParams& prm) {
  using namespace regions;
  const std::size_t n = std::size_t(f.width) * f.height;
  if (f.width <= 2 || f.height <= 2 || f.depth.size() != n || f.rgb.size() != 3 * n)
    throw Error("ground", "the frame has no depth or colour image of its size");
  if (f.K.fx <= 0 || f.K.fy <= 0) throw Error("ground", "the frame has no valid intrinsics");
  const PixelGeometry g = liftPixels(f);
  const std::vector<std::uint8_t> obj = isolateObject(f, g, prm.tableClearance);

  PartRegionMap out;
  out.width = f.width;
  out.height = f.height;
  out.label.assign(n, -1);
  out.cameraRight = f.T_world_cam.linear().col(0).cast<float>();

  // 1. Facets: object pixels not on a depth jump, crease or colour edge, connected.
  Facets facets = findFacets(f, g, obj, prm);
  if (facets.count <= 0) return out;
  assignEdgePixels(f, obj, facets);
  keepEdgePixelsOnTheirSurface(f, g, facets);

  // 2. Facets of one colour that touch without a depth jump are one part.
  const std::vector<FacetStats> fs = facetColours(f, facets);
  const Borders borders = facetBorders(f, g, facets, prm);
  UnionFind uf{facets.count};
  mergeFacetsOfOneColour(fs, borders, prm, uf);
  absorbSlivers(fs, borders, prm, uf);

  // 2b. Faces of one part: groups of one chromaticity whose common border is convex or
  // smooth, never concave and no occluding contour, are one part seen from two sides (the
  // top and the side of a cap differ in brightness only). Repeated until nothing joins.
  joinFacesOfOnePart(fs, borders, prm, uf);

  // 3. Regions and their attributes.
  labelRegions(facets, uf, out);
  const std::vector<std::vector<Eigen::Vector3f>> pts = measureRegions(f, g, out);
  measureStandoff(f, g, pts, out);
  return out;
}

} // namespace adarpg
