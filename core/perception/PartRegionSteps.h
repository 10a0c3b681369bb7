#pragma once
/// The steps of proposePartRegions (perception/PartRegions.h), for its two source files only:
/// the pixels lifted into 3D, the facets the edges leave and their merging into parts
/// (PartFacets.cpp), and the regions' attributes (PartRegions.cpp).
#include "core/perception/PartRegions.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace adarpg::regions {

struct PixelGeometry {
  std::vector<Eigen::Vector3f> cam, world, normal; // camera frame, world frame, camera-frame normal
  std::vector<std::uint8_t> valid;
};

inline float colourAngle(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float c = a.dot(b) / std::max(1e-6f, a.norm() * b.norm());
  return std::acos(std::clamp(c, -1.f, 1.f));
}

inline Eigen::Vector3f rgbAt(const Frame& f, std::size_t i) {
  // +2/255 keeps black pixels from having an undefined colour direction.
  return Eigen::Vector3f(f.rgb[3 * i] + 2.f, f.rgb[3 * i + 1] + 2.f, f.rgb[3 * i + 2] + 2.f) / 255.f;
}

inline float ratio(float a, float b) { return std::max(a, b) / std::max(1e-4f, std::min(a, b)); }

/// Chromaticity (colour without brightness): shading changes brightness from face to face of
/// one part, rarely its hue.
/// (max - min) / max of a colour (a sum of colours does as well): 0 for greys.
inline float saturation(const Eigen::Vector3f& rgb) {
  const float mx = rgb.maxCoeff();
  return mx > 0 ? (mx - rgb.minCoeff()) / mx : 0.f;
}

inline float chromaAngle(Eigen::Vector3f a, Eigen::Vector3f b, float na, float nb) {
  // Sums of na and nb pixels (rgbAt's +2/255 keeps black defined).
  a /= std::max(1.f, na);
  b /= std::max(1.f, nb);
  const Eigen::Vector3f ca = a / a.sum(), cb = b / b.sum();
  const float c = ca.dot(cb) / std::max(1e-9f, ca.norm() * cb.norm());
  return std::acos(std::clamp(c, -1.f, 1.f));
}

/// True when pixels i and j lie across a depth discontinuity.
inline bool depthJump(const Frame& f, const PixelGeometry& g, std::size_t i, std::size_t j) {
  const float lim = std::max(0.004f, 4.f * g.cam[i].z() / float(f.K.fx));
  return (g.cam[i] - g.cam[j]).norm() > lim;
}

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
  /// Of the compared pairs, those where the first (second) facet's surface stands in front of
  /// the other's, parallel to it, by a step too low for a depth jump (a button's rim).
  std::size_t firstRaised = 0, secondRaised = 0;
  void add(const Border& o) {
    pairs += o.pairs, jumps += o.jumps, convex += o.convex, concave += o.concave, smooth += o.smooth;
    firstRaised += o.firstRaised, secondRaised += o.secondRaised;
  }
  /// The same border seen from the other side (first and second swapped).
  Border flipped() const {
    Border b = *this;
    std::swap(b.firstRaised, b.secondRaised);
    return b;
  }
};

/// Facet pair (smaller index first) -> their common border.
using Borders = std::map<std::pair<int, int>, Border>;

/// The facets of the object: connected pixels off every edge, then every object pixel's facet.
struct Facets {
  cv::Mat interior;         ///< CV_8U: 1 off every depth jump, crease and colour edge
  cv::Mat labels;           ///< CV_32S: connected interiors, 1 + facet index (0: an edge pixel)
  int count = 0;            ///< number of facets
  std::vector<int> facetOf; ///< per pixel: facet index, -1 in none
};

// Steps of PartFacets.cpp, in their order.

/// Step 1: the object's pixels off depth jumps, creases and colour edges, connected (no
/// pixel assigned yet).
Facets findFacets(const Frame& f, const PixelGeometry& g, const std::vector<std::uint8_t>& obj,
                  const PartRegionParams& prm);
/// Edge pixels join the facet they resemble most (watershed on the colour image).
void assignEdgePixels(const Frame& f, const std::vector<std::uint8_t>& obj, Facets& facets);
/// Edge pixels the watershed handed across a silhouette go to the surface they continue.
void keepEdgePixelsOnTheirSurface(const Frame& f, const PixelGeometry& g, Facets& facets);
/// Step 2: facet sizes and colours (from their interiors), and the borders between facets.
std::vector<FacetStats> facetColours(const Frame& f, const Facets& facets);
Borders facetBorders(const Frame& f, const PixelGeometry& g, const Facets& facets, const PartRegionParams& prm);
/// Whether the smaller of two facets (or groups) stands in front of the larger along most of
/// their border, by a step too low for a depth jump: a button or a rim raised out of its surface.
bool raisedPiece(const Border& b, std::size_t firstPixels, std::size_t secondPixels, const PartRegionParams& prm);
/// Facets of one colour that touch without a depth jump, a concave seam or a raised step are one part.
void mergeFacetsOfOneColour(const std::vector<FacetStats>& fs, const Borders& borders, const PartRegionParams& prm,
                            UnionFind& uf);
/// Groups too small to be parts join the neighbour they border most.
void absorbSlivers(const std::vector<FacetStats>& fs, const Borders& borders, const PartRegionParams& prm,
                   UnionFind& uf);
/// Step 2b: groups that are faces or moulded pieces of one part join, until none does.
void joinFacesOfOnePart(const std::vector<FacetStats>& fs, const Borders& borders, const PartRegionParams& prm,
                        UnionFind& uf);

} // namespace adarpg::regions
