#include "perception/PartRegions.h"
#include "common/Error.h"

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace adarpg {
namespace {

struct PixelGeometry {
  std::vector<Eigen::Vector3f> cam, world, normal; // camera frame, world frame, camera-frame normal
  std::vector<std::uint8_t> valid;
};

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

float colourAngle(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float c = a.dot(b) / std::max(1e-6f, a.norm() * b.norm());
  return std::acos(std::clamp(c, -1.f, 1.f));
}

Eigen::Vector3f rgbAt(const Frame& f, std::size_t i) {
  // +2/255 keeps black pixels from having an undefined colour direction.
  return Eigen::Vector3f(f.rgb[3 * i] + 2.f, f.rgb[3 * i + 1] + 2.f, f.rgb[3 * i + 2] + 2.f) / 255.f;
}

float ratio(float a, float b) { return std::max(a, b) / std::max(1e-4f, std::min(a, b)); }

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(std::size_t(n)) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) { return p[x] == x ? x : p[x] = find(p[x]); }
  void unite(int a, int b) { p[find(a)] = find(b); }
};

struct FacetStats {
  std::size_t n = 0, interior = 0;
  Eigen::Vector3f rgb = Eigen::Vector3f::Zero();
};

struct Border {
  std::size_t pairs = 0, jumps = 0;
  std::size_t convex = 0, concave = 0, smooth = 0; // pairs whose surfaces could be compared
  void add(const Border& o) {
    pairs += o.pairs, jumps += o.jumps, convex += o.convex, concave += o.concave, smooth += o.smooth;
  }
};

/// Chromaticity (colour without brightness): shading changes brightness from face to face of
/// one part, rarely its hue.
/// (max - min) / max of a colour (a sum of colours does as well): 0 for greys.
float saturation(const Eigen::Vector3f& rgb) {
  const float mx = rgb.maxCoeff();
  return mx > 0 ? (mx - rgb.minCoeff()) / mx : 0.f;
}

float chromaAngle(Eigen::Vector3f a, Eigen::Vector3f b, float na, float nb) {
  // Sums of na and nb pixels (rgbAt's +2/255 keeps black defined).
  a /= std::max(1.f, na);
  b /= std::max(1.f, nb);
  const Eigen::Vector3f ca = a / a.sum(), cb = b / b.sum();
  const float c = ca.dot(cb) / std::max(1e-9f, ca.norm() * cb.norm());
  return std::acos(std::clamp(c, -1.f, 1.f));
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
constexpr float kPieceGrey = 0.25f;        // and of its finish: both grey (saturation below this)...
constexpr float kPieceChromaDeg = 3.f;     // ... or of one hue

bool sameFinish(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  if (saturation(a) < kPieceGrey && saturation(b) < kPieceGrey) return true;
  return chromaAngle(a, b, 1.f, 1.f) * 180.f / float(M_PI) <= kPieceChromaDeg;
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
  // Which regions touch.
  std::vector<std::vector<std::uint8_t>> touches(static_cast<std::size_t>(nr), std::vector<std::uint8_t>(std::size_t(nr), 0));
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      const int l = out.label[i];
      if (l < 0) continue;
      for (std::size_t j : {u + 1 < f.width ? i + 1 : i, v + 1 < f.height ? i + f.width : i}) {
        const int m = out.label[j];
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
        if (ring.at<std::uint8_t>(v - v0, u - u0) && l >= 0 && l != R.id && out.regions[std::size_t(l)].pixels > R.pixels)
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
    if (plane.axes.eigenvalues()(1) * float(hostPts.size()) < 1e-10f) continue; // the ring is a line: no plane to stand on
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
        if (in[std::size_t(o)] || !touches[std::size_t(R.assembly[k])][std::size_t(o)] || o == hostId || o == out.bodyRegion ||
            O.extent > kPieceExtent || O.pixels > R.pixels || !sameFinish(R.meanRgb, O.meanRgb))
          continue;
        const float above = medianAbove(o, c, nrm);
        if (above < kPieceStandoff || above > R.standoff + kPieceStandoff) continue;
        in[std::size_t(o)] = 1;
        R.assembly.push_back(o);
      }
  }
}

} // namespace

PartRegionMap proposePartRegions(const Frame& f, const PartRegionParams& prm) {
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

  // 1. Facets: object pixels not on a depth jump, crease or colour edge, connected.
  const float cosCrease = std::cos(prm.creaseDeg * float(M_PI) / 180.f);
  const float colourLim = prm.colourAngleDeg * float(M_PI) / 180.f;
  auto jump = [&](std::size_t i, std::size_t j) {
    const float lim = std::max(0.004f, 4.f * g.cam[i].z() / float(f.K.fx));
    return (g.cam[i] - g.cam[j]).norm() > lim;
  };
  cv::Mat interior(f.height, f.width, CV_8U, cv::Scalar(0));
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (!obj[i]) continue;
      bool edge = false;
      const std::size_t nb[2] = {u + 1 < f.width ? i + 1 : i, v + 1 < f.height ? i + f.width : i};
      for (std::size_t j : nb) {
        if (j == i || !obj[j]) continue;
        if (jump(i, j)) edge = true;
        const Eigen::Vector3f a = rgbAt(f, i), b = rgbAt(f, j);
        if (colourAngle(a, b) > colourLim || ratio(a.sum(), b.sum()) > prm.brightnessStep) edge = true;
        if (g.normal[i].squaredNorm() > 0 && g.normal[j].squaredNorm() > 0 && g.normal[i].dot(g.normal[j]) < cosCrease)
          edge = true;
      }
      if (!edge) interior.at<std::uint8_t>(v, u) = 1;
    }
  cv::Mat facets;
  const int nFacets = cv::connectedComponents(interior, facets, 4, CV_32S);
  if (nFacets <= 1) return out;
  // Edge pixels join the facet they resemble most (watershed on the colour image).
  cv::Mat markers(f.height, f.width, CV_32S, cv::Scalar(0));
  const int bgMarker = nFacets;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      const int l = facets.at<int>(v, u);
      markers.at<int>(v, u) = !obj[i] ? bgMarker : l; // 0: edge pixel still to assign
    }
  cv::Mat bgr(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  cv::watershed(bgr, markers);
  std::vector<int> facetOf(n, -1);
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (!obj[i]) continue;
      int l = markers.at<int>(v, u);
      if (l <= 0 || l >= bgMarker) { // a watershed line: take any object neighbour's facet
        for (int dv = -1; dv <= 1 && l <= 0; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu < 0 || vv < 0 || uu >= f.width || vv >= f.height) continue;
            const int m = markers.at<int>(vv, uu);
            if (m > 0 && m < bgMarker) { l = m; break; }
          }
        if (l <= 0 || l >= bgMarker) continue;
      }
      facetOf[i] = l - 1;
    }
  // The watershed follows colour only: beside a silhouette of similar hue (a red handle over a
  // red drip tray) it hands the far surface's edge pixels to the near facet. An edge pixel
  // joins a facet whose interior lies next to it without a depth jump, the commonest such one.
  const std::vector<int> watershedFacet = facetOf;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (watershedFacet[i] < 0 || interior.data[i]) continue;
      std::map<int, int> continuous;
      int behind = 0, before = 0; // interior pixels across a depth jump, nearer and farther
      for (int dv = -2; dv <= 2; ++dv)
        for (int du = -2; du <= 2; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= f.width || vv >= f.height) continue;
          const std::size_t j = std::size_t(vv) * f.width + uu;
          if (!interior.data[j]) continue;
          if (!jump(i, j)) ++continuous[facets.at<int>(vv, uu) - 1];
          else ++(g.cam[i].z() > g.cam[j].z() ? behind : before);
        }
      // Far side of a silhouette with no facet of its own in reach (the table just above its
      // clearance beside a handle): a stray pixel of what lies behind, in no part.
      if (continuous.empty()) {
        if (behind > 0 && before == 0) facetOf[i] = -1;
        continue;
      }
      if (continuous.count(watershedFacet[i])) continue;
      facetOf[i] = std::max_element(continuous.begin(), continuous.end(),
                                    [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    }

  // 2. Facets of one colour that touch without a depth jump are one part.
  const int nf = nFacets - 1;
  std::vector<FacetStats> fs(static_cast<std::size_t>(nf));
  // Colours from facet interiors only: edge pixels blend the neighbours' colours.
  for (std::size_t i = 0; i < n; ++i)
    if (facetOf[i] >= 0) {
      ++fs[facetOf[i]].n;
      if (interior.data[i]) ++fs[facetOf[i]].interior, fs[facetOf[i]].rgb += rgbAt(f, i);
    }
  for (auto& s : fs)
    if (s.interior > 0) s.rgb *= float(s.n) / float(s.interior); // a mean over n pixels, as below
  std::map<std::pair<int, int>, Border> borders;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (facetOf[i] < 0) continue;
      const std::size_t nb[2] = {u + 1 < f.width ? i + 1 : i, v + 1 < f.height ? i + f.width : i};
      for (std::size_t j : nb) {
        if (j == i || facetOf[j] < 0 || facetOf[j] == facetOf[i]) continue;
        auto key = std::minmax(facetOf[i], facetOf[j]);
        Border& b = borders[{key.first, key.second}];
        ++b.pairs;
        if (jump(i, j)) { ++b.jumps; continue; }
        // Convexity after LCCP (Stein et al.): with a, e a few pixels inside either facet,
        // (n_a - n_e) . (x_a - x_e) > 0 where the surface bends outward. Faces of one part
        // meet at convex edges, a part meets what it is mounted on at a concave one.
        const std::ptrdiff_t step = std::ptrdiff_t(j) - std::ptrdiff_t(i);
        for (int k = 3; k >= 1; --k) {
          const std::ptrdiff_t a = std::ptrdiff_t(i) - k * step, e = std::ptrdiff_t(j) + k * step;
          if (a < 0 || e < 0 || a >= std::ptrdiff_t(n) || e >= std::ptrdiff_t(n)) continue;
          if ((step == 1) && (u - k < 0 || u + 1 + k >= f.width)) continue;
          if (facetOf[a] != facetOf[i] || facetOf[e] != facetOf[j]) continue;
          const Eigen::Vector3f &na = g.normal[a], &ne = g.normal[e];
          if (na.squaredNorm() == 0 || ne.squaredNorm() == 0) continue;
          const Eigen::Vector3f d = g.cam[a] - g.cam[e];
          const float c = (na - ne).dot(d) / std::max(1e-9f, d.norm());
          if (c > prm.convexity) ++b.convex;
          else if (c < -prm.convexity) ++b.concave;
          else ++b.smooth;
          break;
        }
      }
    }
  UnionFind uf{nf};
  const float mergeLim = prm.mergeAngleDeg * float(M_PI) / 180.f;
  for (const auto& [key, b] : borders) {
    if (b.pairs < 3 || b.jumps * 2 > b.pairs) continue; // an occluding contour separates parts
    // A part meets what it is mounted on at a concave seam, whatever their colours (a grey
    // handle on a grey door): such facets stay apart here; 2b joins a part's own pieces.
    const std::size_t judged = b.convex + b.concave + b.smooth;
    if (judged >= 3 && double(b.concave) > prm.concaveShare * double(judged)) continue;
    const Eigen::Vector3f a = fs[key.first].rgb / float(fs[key.first].n), c = fs[key.second].rgb / float(fs[key.second].n);
    if (colourAngle(a, c) < mergeLim && ratio(a.sum(), c.sum()) < prm.mergeBrightness) uf.unite(key.first, key.second);
  }
  // Slivers left by the edge detector join the neighbour they border most without a depth
  // jump (a speck of a tray's side face beside a handle in front of it is the tray's); only a
  // sliver that touches every neighbour across a jump goes by the whole border.
  std::vector<std::size_t> groupSize(static_cast<std::size_t>(nf), 0);
  for (int k = 0; k < nf; ++k) groupSize[uf.find(k)] += fs[k].n;
  std::map<std::pair<int, int>, Border> groupBorder;
  for (const auto& [key, b] : borders) {
    const int ga = uf.find(key.first), gb = uf.find(key.second);
    if (ga != gb) groupBorder[std::minmax(ga, gb)].add(b);
  }
  using Reach = std::pair<std::size_t, std::size_t>; // (border without a jump, whole border)
  std::map<int, std::pair<Reach, int>> bestNeighbour;  // small group -> (reach, neighbour)
  for (const auto& [key, b] : groupBorder)
    for (auto [s, o] : {std::pair{key.first, key.second}, std::pair{key.second, key.first}}) {
      const Reach reach{b.pairs - b.jumps, b.pairs};
      if (groupSize[s] < std::size_t(prm.minRegionPixels) && reach > bestNeighbour[s].first) bestNeighbour[s] = {reach, o};
    }
  for (const auto& [s, nb] : bestNeighbour)
    if (nb.first.second > 0) uf.unite(s, nb.second);

  // 2b. Faces of one part: groups of one chromaticity whose common border is convex or
  // smooth, never concave and no occluding contour, are one part seen from two sides (the
  // top and the side of a cap differ in brightness only). Repeated until nothing joins.
  {
    std::vector<Eigen::Vector3f> rgbSum(static_cast<std::size_t>(nf), Eigen::Vector3f::Zero());
    std::vector<float> countSum(static_cast<std::size_t>(nf), 0.f);
    for (bool joined = true; joined;) {
      joined = false;
      std::fill(rgbSum.begin(), rgbSum.end(), Eigen::Vector3f::Zero());
      std::fill(countSum.begin(), countSum.end(), 0.f);
      for (int k = 0; k < nf; ++k) rgbSum[uf.find(k)] += fs[k].rgb, countSum[uf.find(k)] += float(fs[k].n);
      std::map<std::pair<int, int>, Border> groupBorders;
      for (const auto& [key, b] : borders) {
        const int ga = uf.find(key.first), gb = uf.find(key.second);
        if (ga != gb) groupBorders[std::minmax(ga, gb)].add(b);
      }
      for (const auto& [key, b] : groupBorders) {
        const std::size_t judged = b.convex + b.concave + b.smooth;
        if (b.pairs < b.jumps + 3 || judged < 2) continue; // they must touch somewhere
        if (uf.find(key.first) == uf.find(key.second)) continue;
        const float chroma = chromaAngle(rgbSum[key.first], rgbSum[key.second], countSum[key.first], countSum[key.second]) *
                             180.f / float(M_PI);
        // Two faces of one part: a convex or smooth seam, seldom an occluding contour.
        const bool faces = double(b.concave) <= prm.concaveShare * double(judged) &&
                           double(b.jumps) <= prm.faceJumpShare * double(b.pairs) && chroma <= prm.faceChromaDeg;
        // A knob, clip or wing moulded on a cap meets it at a concave seam, or stands in front
        // of it, and has its very hue; a part of another hue mounted there does not join.
        // Greys have no hue to share: grey pieces join this way only when of comparable size
        // (a wing on a switch), never a small piece on a large one (a handle on a grey lid).
        const bool coloured = saturation(rgbSum[key.first]) >= prm.attachedSaturation &&
                              saturation(rgbSum[key.second]) >= prm.attachedSaturation;
        const float sizeRatio = std::max(countSum[key.first], countSum[key.second]) /
                                std::max(1.f, std::min(countSum[key.first], countSum[key.second]));
        const bool attached = chroma <= prm.attachedChromaDeg && (coloured || sizeRatio <= prm.greyPieceRatio);
        if (!faces && !attached) continue;
        uf.unite(key.first, key.second);
        joined = true;
      }
    }
  }

  // 3. Regions and their attributes.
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
    R.radial = (c.head<2>() - axis).norm();
    for (const auto& p : P) out.objectRadius = std::max(out.objectRadius, (p.head<2>() - axis).norm());
    if (R.pixels > biggest) biggest = R.pixels, out.bodyRegion = r;
  }
  measureStandoff(f, g, pts, out);
  return out;
}

} // namespace adarpg


