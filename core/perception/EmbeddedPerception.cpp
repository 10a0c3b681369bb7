#include "core/perception/EmbeddedPerception.h"
#include "core/common/Error.h"
#include "core/perception/PartLexicon.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string_view>

namespace adarpg {
namespace {

std::size_t frameKey(const Frame& f) {
  auto h = [](const void* p, std::size_t n) {
    return std::hash<std::string_view>()(std::string_view(static_cast<const char*>(p), n));
  };
  std::size_t k = h(f.rgb.data(), f.rgb.size()) ^ (h(f.depth.data(), f.depth.size() * sizeof(float)) * 31);
  const Eigen::Matrix4d T = f.T_world_cam.matrix();
  k ^= h(T.data(), sizeof(double) * 16) * 131;
  const double K[4] = {f.K.fx, f.K.fy, f.K.cx, f.K.cy};
  return k ^ (h(K, sizeof K) * 1031);
}

struct PixelBox {
  int x0, y0, x1, y1;
  double area() const { return x1 > x0 && y1 > y0 ? double(x1 - x0) * (y1 - y0) : 0.0; }
};

double iou(const PixelBox& a, const PixelBox& b) {
  const PixelBox i{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
  const double inter = i.area(), uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

PixelBox unite(const PixelBox& a, const PixelBox& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

// A logistic squash of the score margin over the runner-up: a confidence in (0, 1).
double confidence(double best, double second) { return 1.0 / (1.0 + std::exp(-2.0 * (best - second))); }

} // namespace

std::shared_ptr<const PartRegionMap> PartRegionCache::regionsOf(const Frame& frame) {
  const std::size_t key = frameKey(frame);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!last_ || key != key_) {
    last_ = std::make_shared<const PartRegionMap>(proposePartRegions(frame, params_));
    key_ = key;
  }
  return last_;
}

EmbeddedGrounder::EmbeddedGrounder(std::shared_ptr<PartRegionCache> cache) : cache_(std::move(cache)) {
  if (!cache_) cache_ = std::make_shared<PartRegionCache>();
}

std::vector<Box> EmbeddedGrounder::ground(const Frame& frame, const std::string& text) {
  const auto map = cache_->regionsOf(frame);
  const PartQuery q = parsePartQuery(text);
  std::vector<std::pair<double, const PartRegion*>> scored;
  const std::vector<double> scores = scorePartRegions(q, *map);
  for (const auto& r : map->regions) scored.emplace_back(scores[std::size_t(r.id)], &r);
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  // A part one grasps on a surface is all of what stands out there with the best piece: the
  // box takes the whole assembly (a lever with its stem and base plate).
  const bool mounted = std::count(q.positive.begin(), q.positive.end(), PartCue::Mounted) > 0;
  std::vector<Box> out;
  for (std::size_t k = 0; k < scored.size(); ++k) {
    const PartRegion& r = *scored[k].second;
    PixelBox pb{r.x0, r.y0, r.x1, r.y1};
    if (mounted)
      for (int piece : r.assembly) {
        const PartRegion& p = map->regions[std::size_t(piece)];
        pb = unite(pb, PixelBox{p.x0, p.y0, p.x1, p.y1});
      }
    Box b;
    b.x0 = pb.x0, b.y0 = pb.y0, b.x1 = pb.x1, b.y1 = pb.y1;
    const double next = k + 1 < scored.size() ? scored[k + 1].first : scored[k].first - 2.0;
    b.score = confidence(scored[k].first, next);
    b.phrase = q.head.empty() ? "object part" : q.head;
    out.push_back(b);
  }
  return out;
}

EmbeddedSegmenter::EmbeddedSegmenter(std::shared_ptr<PartRegionCache> cache) : cache_(std::move(cache)) {
  if (!cache_) cache_ = std::make_shared<PartRegionCache>();
}

Mask EmbeddedSegmenter::segment(const Frame& frame, const Box& box) {
  const auto map = cache_->regionsOf(frame);
  Mask m;
  m.width = frame.width;
  m.height = frame.height;
  m.data.assign(std::size_t(frame.width) * frame.height, 0);
  const PixelBox pb{std::max(0, int(std::floor(box.x0))), std::max(0, int(std::floor(box.y0))),
                    std::min(frame.width, int(std::ceil(box.x1))), std::min(frame.height, int(std::ceil(box.y1)))};
  if (pb.area() <= 0) throw Error("segment", "the prompt box lies outside the image");
  std::vector<std::size_t> inside(map->regions.size(), 0);
  for (int v = pb.y0; v < pb.y1; ++v)
    for (int u = pb.x0; u < pb.x1; ++u) {
      const int l = map->label[std::size_t(v) * frame.width + u];
      if (l >= 0) ++inside[std::size_t(l)];
    }
  auto boxOf = [&](const PartRegion& r) { return PixelBox{r.x0, r.y0, r.x1, r.y1}; };
  // The seed: the region mostly inside the box whose own box matches the prompt best.
  int seed = -1;
  double seedIou = 0;
  for (const auto& r : map->regions) {
    if (inside[std::size_t(r.id)] < 0.6 * double(r.pixels)) continue;
    const double s = iou(boxOf(r), pb);
    if (s > seedIou) seedIou = s, seed = r.id;
  }
  if (seed < 0) { // a loose box from another grounder: the region filling most of it
    std::size_t most = 0;
    for (const auto& r : map->regions)
      if (inside[std::size_t(r.id)] > most) most = inside[std::size_t(r.id)], seed = r.id;
    if (seed < 0) return m; // nothing of the object inside the box
    seedIou = iou(boxOf(map->regions[std::size_t(seed)]), pb);
  }
  std::vector<std::uint8_t> chosen(map->regions.size(), 0);
  chosen[std::size_t(seed)] = 1;
  PixelBox joined = boxOf(map->regions[std::size_t(seed)]);
  // Regions wholly inside the box join when they make the mask explain the box better.
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& r : map->regions) {
      if (chosen[std::size_t(r.id)] || inside[std::size_t(r.id)] < 0.9 * double(r.pixels)) continue;
      const PixelBox u = unite(joined, boxOf(r));
      const double s = iou(u, pb);
      if (s > seedIou + 0.02) chosen[std::size_t(r.id)] = 1, joined = u, seedIou = s, grew = true;
    }
  }
  // What is mounted on the mask's regions within the box belongs to it: a knob on a lid, a
  // button's printed centre (each such region's surrounding surface is a chosen region).
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& r : map->regions)
      if (!chosen[std::size_t(r.id)] && r.host >= 0 && chosen[std::size_t(r.host)] &&
          inside[std::size_t(r.id)] >= 0.9 * double(r.pixels))
        chosen[std::size_t(r.id)] = 1, grew = true;
  }
  for (int v = pb.y0; v < pb.y1; ++v)
    for (int u = pb.x0; u < pb.x1; ++u) {
      const std::size_t i = std::size_t(v) * frame.width + u;
      const int l = map->label[i];
      if (l >= 0 && chosen[std::size_t(l)]) m.data[i] = 1;
    }
  m.score = seedIou;
  return m;
}

} // namespace adarpg
