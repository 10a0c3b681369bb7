// Steps 1 to 2b of proposePartRegions: the facets that edges leave, and their merging into parts.
#include "core/perception/PartRegionSteps.h"

#include <opencv2/imgproc.hpp>

namespace adarpg::regions {

Facets findFacets(const Frame& f, const PixelGeometry& g, const std::vector<std::uint8_t>& obj,
                  const PartRegionParams& prm) {
  const float cosCrease = std::cos(prm.creaseDeg * float(M_PI) / 180.f);
  const float colourLim = prm.colourAngleDeg * float(M_PI) / 180.f;
  Facets facets;
  facets.interior = cv::Mat(f.height, f.width, CV_8U, cv::Scalar(0));
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (!obj[i]) continue;
      bool edge = false;
      const std::size_t nb[2] = {u + 1 < f.width ? i + 1 : i, v + 1 < f.height ? i + f.width : i};
      for (std::size_t j : nb) {
        if (j == i || !obj[j]) continue;
        if (depthJump(f, g, i, j)) edge = true;
        const Eigen::Vector3f a = rgbAt(f, i), b = rgbAt(f, j);
        if (colourAngle(a, b) > colourLim || ratio(a.sum(), b.sum()) > prm.brightnessStep) edge = true;
        if (g.normal[i].squaredNorm() > 0 && g.normal[j].squaredNorm() > 0 && g.normal[i].dot(g.normal[j]) < cosCrease)
          edge = true;
      }
      if (!edge) facets.interior.at<std::uint8_t>(v, u) = 1;
    }
  facets.count = cv::connectedComponents(facets.interior, facets.labels, 4, CV_32S) - 1;
  return facets;
}

void assignEdgePixels(const Frame& f, const std::vector<std::uint8_t>& obj, Facets& facets) {
  const std::size_t n = std::size_t(f.width) * f.height;
  cv::Mat markers(f.height, f.width, CV_32S, cv::Scalar(0));
  const int bgMarker = facets.count + 1;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      const int l = facets.labels.at<int>(v, u);
      markers.at<int>(v, u) = !obj[i] ? bgMarker : l; // 0: edge pixel still to assign
    }
  cv::Mat bgr(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  cv::watershed(bgr, markers);
  facets.facetOf.assign(n, -1);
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
            if (m > 0 && m < bgMarker) {
              l = m;
              break;
            }
          }
        if (l <= 0 || l >= bgMarker) continue;
      }
      facets.facetOf[i] = l - 1;
    }
}

void keepEdgePixelsOnTheirSurface(const Frame& f, const PixelGeometry& g, Facets& facets) {
  // The watershed follows colour only: beside a silhouette of similar hue (a red handle over a
  // red drip tray) it hands the far surface's edge pixels to the near facet. An edge pixel
  // joins a facet whose interior lies next to it without a depth jump, the commonest such one.
  const std::vector<int> watershedFacet = facets.facetOf;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      if (watershedFacet[i] < 0 || facets.interior.data[i]) continue;
      std::map<int, int> continuous;
      int behind = 0, before = 0; // interior pixels across a depth jump, nearer and farther
      for (int dv = -2; dv <= 2; ++dv)
        for (int du = -2; du <= 2; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= f.width || vv >= f.height) continue;
          const std::size_t j = std::size_t(vv) * f.width + uu;
          if (!facets.interior.data[j]) continue;
          if (!depthJump(f, g, i, j))
            ++continuous[facets.labels.at<int>(vv, uu) - 1];
          else
            ++(g.cam[i].z() > g.cam[j].z() ? behind : before);
        }
      // Far side of a silhouette with no facet of its own in reach (the table just above its
      // clearance beside a handle): a stray pixel of what lies behind, in no part.
      if (continuous.empty()) {
        if (behind > 0 && before == 0) facets.facetOf[i] = -1;
        continue;
      }
      if (continuous.count(watershedFacet[i])) continue;
      facets.facetOf[i] = std::max_element(continuous.begin(), continuous.end(), [](const auto& a, const auto& b) {
                            return a.second < b.second;
                          })->first;
    }
}

std::vector<FacetStats> facetColours(const Frame& f, const Facets& facets) {
  const std::size_t n = std::size_t(f.width) * f.height;
  std::vector<FacetStats> fs(static_cast<std::size_t>(facets.count));
  // Colours from facet interiors only: edge pixels blend the neighbours' colours.
  for (std::size_t i = 0; i < n; ++i)
    if (facets.facetOf[i] >= 0) {
      ++fs[facets.facetOf[i]].n;
      if (facets.interior.data[i]) ++fs[facets.facetOf[i]].interior, fs[facets.facetOf[i]].rgb += rgbAt(f, i);
    }
  for (auto& s : fs)
    if (s.interior > 0) s.rgb *= float(s.n) / float(s.interior); // a mean over n pixels, as below
  return fs;
}

Borders facetBorders(const Frame& f, const PixelGeometry& g, const Facets& facets, const PartRegionParams& prm) {
  const std::size_t n = std::size_t(f.width) * f.height;
  const std::vector<int>& facetOf = facets.facetOf;
  Borders borders;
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
        if (depthJump(f, g, i, j)) {
          ++b.jumps;
          continue;
        }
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
          if (c > prm.convexity)
            ++b.convex;
          else if (c < -prm.convexity)
            ++b.concave;
          else
            ++b.smooth;
          // A step between parallel surfaces, too low for a depth jump: the offset between the
          // two tangent planes, (x_a - x_e) . (n_a + n_e) / 2, which bending alone leaves at
          // about zero (a crease or a curve is symmetric in it) and a raised rim does not.
          const float stepMin = std::max(prm.stepMetres, g.cam[i].z() / float(f.K.fx));
          if (na.dot(ne) > std::cos(prm.stepParallelDeg * float(M_PI) / 180.f)) {
            const float h = 0.5f * d.dot(na + ne);
            if (std::abs(h) > stepMin) ++((h > 0) == (facetOf[i] == key.first) ? b.firstRaised : b.secondRaised);
          }
          break;
        }
      }
    }
  return borders;
}

bool raisedPiece(const Border& b, std::size_t firstPixels, std::size_t secondPixels, const PartRegionParams& prm) {
  const std::size_t judged = b.convex + b.concave + b.smooth;
  const std::size_t raised = firstPixels < secondPixels ? b.firstRaised : b.secondRaised;
  return judged >= 3 && double(raised) > prm.raisedShare * double(judged);
}

void mergeFacetsOfOneColour(const std::vector<FacetStats>& fs, const Borders& borders, const PartRegionParams& prm,
                            UnionFind& uf) {
  const float mergeLim = prm.mergeAngleDeg * float(M_PI) / 180.f;
  for (const auto& [key, b] : borders) {
    if (b.pairs < 3 || b.jumps * 2 > b.pairs) continue; // an occluding contour separates parts
    // A part meets what it is mounted on at a concave seam, whatever their colours (a grey
    // handle on a grey door): such facets stay apart here; 2b joins a part's own pieces.
    const std::size_t judged = b.convex + b.concave + b.smooth;
    if (judged >= 3 && double(b.concave) > prm.concaveShare * double(judged)) continue;
    if (raisedPiece(b, fs[key.first].n, fs[key.second].n, prm)) continue;
    const Eigen::Vector3f a = fs[key.first].rgb / float(fs[key.first].n),
                          c = fs[key.second].rgb / float(fs[key.second].n);
    if (colourAngle(a, c) < mergeLim && ratio(a.sum(), c.sum()) < prm.mergeBrightness) uf.unite(key.first, key.second);
  }
}

void absorbSlivers(const std::vector<FacetStats>& fs, const Borders& borders, const PartRegionParams& prm,
                   UnionFind& uf) {
  const int nf = int(fs.size());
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
  using Reach = std::pair<std::size_t, std::size_t>;  // (border without a jump, whole border)
  std::map<int, std::pair<Reach, int>> bestNeighbour; // small group -> (reach, neighbour)
  for (const auto& [key, b] : groupBorder)
    for (auto [s, o] : {std::pair{key.first, key.second}, std::pair{key.second, key.first}}) {
      const Reach reach{b.pairs - b.jumps, b.pairs};
      if (groupSize[s] < std::size_t(prm.minRegionPixels) && reach > bestNeighbour[s].first)
        bestNeighbour[s] = {reach, o};
    }
  for (const auto& [s, nb] : bestNeighbour)
    if (nb.first.second > 0) uf.unite(s, nb.second);
}

void joinFacesOfOnePart(const std::vector<FacetStats>& fs, const Borders& borders, const PartRegionParams& prm,
                        UnionFind& uf) {
  const int nf = int(fs.size());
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
      if (ga != gb) groupBorders[std::minmax(ga, gb)].add(ga < gb ? b : b.flipped());
    }
    for (const auto& [key, b] : groupBorders) {
      const std::size_t judged = b.convex + b.concave + b.smooth;
      if (b.pairs < b.jumps + 3 || judged < 2) continue; // they must touch somewhere
      if (uf.find(key.first) == uf.find(key.second)) continue;
      const float chroma = chromaAngle(rgbSum[key.first], rgbSum[key.second], countSum[key.first],
                                       countSum[key.second]) *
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
      const float smaller = std::min(countSum[key.first], countSum[key.second]);
      const float sizeRatio = std::max(countSum[key.first], countSum[key.second]) / std::max(1.f, smaller);
      // It meets its part along much of its outline (a knob's face ringed by its side), not
      // along one short edge (a slider in the slot it runs in).
      const bool ringed = double(b.pairs) >= prm.attachedOutline * 4.0 * std::sqrt(double(smaller));
      const bool attached = chroma <= prm.attachedChromaDeg && (coloured || sizeRatio <= prm.greyPieceRatio) && ringed;
      if (!faces && !attached) continue;
      if (raisedPiece(b, std::size_t(countSum[key.first]), std::size_t(countSum[key.second]), prm)) continue;
      uf.unite(key.first, key.second);
      joined = true;
    }
  }
}

} // namespace adarpg::regions
