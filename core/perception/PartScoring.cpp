// How well a part region matches a parsed description (PartLexicon.h): each cue measured on the
// region, weighted, and place words ranked among the region's rivals.
#include "core/perception/PartLexicon.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace adarpg {
namespace {

const std::set<std::string> kLargeParts = {"door", "drawer", "lid"};
const std::set<std::string> kFrontParts = {"door", "drawer"};
constexpr double kHandlePanel = 1.25;     // a door's front is at least this many times as long as its handle
constexpr double kFlatPanel = 0.2;        // a panel spreads less than this share across its face as along it
constexpr double kUprightFront = 0.85;    // a face whose normal's |z| reaches this (30 degrees from level) is no front;
constexpr double kUprightFade = 0.15;     // ... one up to 0.7 (45 degrees from upright) is, in full
constexpr float kFingersBehind = 0.0075f; // a handle stands this far out of the door, or fingers cannot reach behind it
constexpr float kPartStandoff = 0.005f;   // a region standing this far out of its surface is a part...
constexpr float kHandleReach = 0.06f;     // ... up to a handle's depth
constexpr double kRivalMargin = 0.5;      // regions scoring within this of the best are its rivals
constexpr float kOnTable = 0.01f;         // a region reaching this close to the table rests on it
constexpr float kSideTie = 0.01f;         // regions this close sideways (m) are neither left nor right of the other
constexpr float kHandSized = 0.3f;        // a hand-sized part is no longer than this (m) ...
constexpr float kBarLength = 1.0f;        // ... but a bar a hand closes round may run a tall door's length
constexpr float kHandWidth = 0.07f;       // ... as long as it is no wider across than a hand closes round
constexpr float kBarElongation = 6.f;     // ... (its posts included, m) and this many times as long as wide

// Hue, saturation and value of a mean colour, for the colour words.
bool colourMatches(PartCue c, const Eigen::Vector3f& rgb) {
  const float mx = rgb.maxCoeff(), mn = rgb.minCoeff();
  const float v = mx, s = mx > 1e-4f ? (mx - mn) / mx : 0.f;
  float h = 0;
  if (mx - mn > 1e-4f) {
    if (mx == rgb.x())
      h = 60.f * std::fmod((rgb.y() - rgb.z()) / (mx - mn), 6.f);
    else if (mx == rgb.y())
      h = 60.f * ((rgb.z() - rgb.x()) / (mx - mn) + 2.f);
    else
      h = 60.f * ((rgb.x() - rgb.y()) / (mx - mn) + 4.f);
    if (h < 0) h += 360.f;
  }
  const bool chromatic = s >= 0.2f && v >= 0.15f;
  switch (c) {
  case PartCue::Black: return v < 0.2f;
  case PartCue::White: return v > 0.7f && s < 0.15f;
  case PartCue::Grey: return s < 0.15f && v >= 0.2f;
  case PartCue::Dark: return v < 0.35f;
  case PartCue::Bright: return v > 0.7f;
  case PartCue::Red: return chromatic && (h < 20 || h >= 340);
  case PartCue::Orange: return chromatic && h >= 20 && h < 45;
  case PartCue::Yellow: return chromatic && h >= 45 && h < 70;
  case PartCue::Green: return chromatic && h >= 70 && h < 170;
  case PartCue::Blue: return chromatic && h >= 170 && h < 260;
  case PartCue::Purple: return chromatic && h >= 260 && h < 340;
  default: return false;
  }
}

/// 1 for the first of `order`, 1/2 for the second, 1/4 ...: "the top one" is a ranking.
double rankScore(const PartRegionMap& map, const PartRegion& r, bool top) {
  int better = 0;
  for (const auto& o : map.regions) {
    if (o.id == r.id || o.pixels < 40) continue;
    // What is mounted on it (a knob on a lid) is no higher part than itself.
    if (o.host == r.id) continue;
    // Heights within 3 mm are a tie: a handle's edge pixels on the lid are no higher part.
    if (top ? o.zTop > r.zTop + 0.003f : (o.id != map.bodyRegion && o.zMedian < r.zMedian - 0.003f)) ++better;
  }
  return std::pow(0.5, better);
}

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

double cueScore(PartCue c, const PartRegion& r, const PartRegionMap& map) {
  std::size_t total = 0;
  for (const auto& o : map.regions) total += o.pixels;
  const double frac = double(r.pixels) / double(std::max<std::size_t>(1, total));
  const double elong = clamp01((r.elongation - 1.4) / 1.6);
  switch (c) {
  case PartCue::Top: return rankScore(map, r, true);
  case PartCue::Bottom: return r.id == map.bodyRegion ? 0.0 : rankScore(map, r, false);
  case PartCue::Elongated: return elong;
  case PartCue::Compact: return 1.0 - elong;
  case PartCue::Small: return 1.0 - clamp01(frac / 0.3);
  case PartCue::Large: return clamp01(frac / 0.3);
  case PartCue::Body: return r.id == map.bodyRegion ? 1.0 : 0.0;
  case PartCue::Protruding: return map.objectRadius > 0 ? clamp01(r.radial / map.objectRadius) : 0.0;
  // A part one grasps on a surface stands in front of it; what lies behind the surface around
  // it (a leg seen below an apron, the far side through a gap) is no such part.
  case PartCue::Mounted: return std::clamp(r.standoff / 0.025, -1.0, 1.0);
  // A button stands out of its panel, if only by a millimetre; a printed icon beside it does not.
  case PartCue::Raised: return clamp01((r.standoff - 0.0003) / 0.0007);
  case PartCue::Left:
  case PartCue::Right: return 0.0; // ranked among the rivals only (scorePartRegions)
  case PartCue::Vertical: return r.verticality;
  case PartCue::Horizontal: return 1.0 - r.verticality;
  default: return colourMatches(c, r.meanRgb) ? 1.0 : 0.0;
  }
}

double weight(PartCue c) {
  switch (c) {
  case PartCue::Top:
  case PartCue::Bottom: return 1.5;
  case PartCue::Elongated:
  case PartCue::Compact:
  case PartCue::Body: return 1.0;
  case PartCue::Small:
  case PartCue::Large:
  case PartCue::Protruding: return 0.7;
  case PartCue::Vertical:
  case PartCue::Horizontal: return 0.5;
  case PartCue::Mounted: return 1.0;
  case PartCue::Raised: return 0.5;
  case PartCue::Left:
  case PartCue::Right: return 1.5;
  default: return 1.5; // colour words are the most specific thing a description says
  }
}

/// Left and right rank a region among its rivals; so do heights for a large part ("the top
/// drawer" is the highest of the drawers, not the cabinet's top panel), while "the cap on top"
/// of a bottle is the highest thing in view.
bool rankedAmongRivals(const PartQuery& q, PartCue c) {
  return isSideCue(c) || (isPlaceCue(c) && kLargeParts.count(q.head) > 0);
}

/// The object's body for a query: the largest region, but a door, drawer or lid may well be
/// larger than what is seen of the rest (a lid seen from above), so for those it is the largest
/// region that reaches down to the table.
int bodyFor(const PartQuery& q, const PartRegionMap& map) {
  if (!kLargeParts.count(q.head)) return map.bodyRegion;
  int body = map.bodyRegion;
  std::size_t most = 0;
  for (const auto& r : map.regions)
    if (r.zMin < kOnTable && r.pixels > most) most = r.pixels, body = r.id;
  return body;
}

/// Whether the description says what a hand takes the part by: a handle, lever, knob ... (the
/// cue of standing out of a surface to be grasped).
bool graspedByAPiece(const PartQuery& q) {
  return std::find(q.positive.begin(), q.positive.end(), PartCue::Mounted) != q.positive.end();
}

/// How upright a face is, 0..1: a front stands up; one tilted 30 degrees from level is none.
double upright(const PartRegion& r) { return clamp01((kUprightFront - std::abs(r.normal.z())) / kUprightFade); }

/// A door's or drawer's handle stands out of the door's or drawer's front, an upright panel
/// longer than itself, not out of a piece no larger than itself beside it (a burner's grate seen
/// edge on above an oven door, out of the grate's dark edge) nor out of a level top (a grate's
/// bar out of the cooktop): how much its standing out counts, 0..1.
double frontShare(const PartQuery& q, const PartRegion& r, const PartRegionMap& map) {
  if (!kFrontParts.count(q.head) || !graspedByAPiece(q) || r.host < 0) return 1.0;
  const PartRegion& host = map.regions[std::size_t(r.host)];
  const double ratio = host.extent / std::max(1e-6f, r.extent);
  return clamp01((ratio - 1.0) / (kHandlePanel - 1.0)) * upright(host);
}

/// Whether some region in view is a piece a hand could take a door, drawer or lid by: one
/// standing out of its surface (a door's out of its front) far enough for fingers to reach
/// behind it.
bool aPieceStandsOut(const PartQuery& q, const PartRegionMap& map) {
  for (const auto& r : map.regions)
    if (r.id != map.bodyRegion && r.pixels >= 40 && r.standoff * frontShare(q, r, map) >= kFingersBehind &&
        r.standoff <= kHandleReach)
      return true;
  return false;
}

/// The score of a region for the cues that describe it alone (not its place among others).
double ownScore(const PartQuery& q, const PartRegion& r, const PartRegionMap& map, std::size_t total, int body) {
  const double frac = double(r.pixels) / double(std::max<std::size_t>(1, total));
  if (q.generic()) return frac; // nothing asked for: the most visible region
  // A door or drawer said to be "a handle" (or a knob ...) is grasped by that: the target is
  // the hand-sized piece on it, not its panel (a drawer's front stands out of a cabinet too).
  const bool large = kLargeParts.count(q.head) > 0 && !graspedByAPiece(q);
  const double panel = frontShare(q, r, map);
  auto score = [&](PartCue c) {
    if (c == PartCue::Body) return r.id == body ? 1.0 : 0.0;
    const double s = cueScore(c, r, map);
    return c == PartCue::Mounted && s > 0 ? s * panel : s;
  };
  double s = 0;
  // A door's or drawer's front, taken as a whole, is a flat upright panel, not the body's shell
  // seen over a corner (its top and side, one region of one colour).
  if (large && kFrontParts.count(q.head)) s += (1.0 - clamp01(r.flatness / kFlatPanel)) * upright(r);
  for (PartCue c : q.positive)
    if (!isPlaceCue(c) || !rankedAmongRivals(q, c)) s += weight(c) * score(c);
  for (PartCue c : q.negative)
    if (!isPlaceCue(c) || !rankedAmongRivals(q, c)) s -= weight(c) * score(c);
  // A named part is a part, not the whole object; specks (slivers along a seam: few pixels,
  // drawn out) are no parts at all. A small round blob is: a microwave's release button,
  // 3 cm across, covers about 700 pixels, 0.4% of the object.
  if (!q.head.empty() && r.id != body) s += 0.3;
  // What stands a handle's depth out of its surface is no seam, however few of the object's
  // pixels it covers (a drawer's handle on a large cabinet); a strip far in front of the
  // surface it is measured against (an edge seen over the tray below it) may still be one.
  const bool standsOut = r.standoff >= kPartStandoff && r.standoff <= kHandleReach;
  const bool few = double(r.pixels) < std::max(40.0, 0.005 * double(total)) && !standsOut;
  if (r.pixels < 40 || (few && r.elongation > 2.0)) s -= 2.0;
  // A hand-sized part is no longer than about 30 cm; a bar asked for (a handle, a rail: drawn
  // out) is held across its width, so it may run the length of a tall fridge's door.
  const bool bar = std::find(q.positive.begin(), q.positive.end(), PartCue::Elongated) != q.positive.end() &&
                   r.elongation >= kBarElongation && r.extent <= kHandWidth * r.elongation;
  const float longest = bar ? kBarLength : kHandSized;
  if (!q.head.empty() && !large) s -= 2.0 * clamp01((r.extent - longest) / 0.15);
  // ... and stands clear of the table: what rests on it is a body, a base or a tray.
  if (!q.head.empty() && !large) s -= 1.5 * (1.0 - clamp01((r.zLow - 0.005) / 0.01));
  return s;
}

/// Whether o comes before r in the order a place word names (higher, lower, further left or
/// right as the camera sees it: along the image's rows, in the world, so that of two handles one
/// above the other the nearer is no further right for being drawn further out by perspective);
/// heights within 3 mm and sideways positions within 1 cm are a tie.
bool before(PartCue c, const PartRegion& o, const PartRegion& r, const PartRegionMap& map) {
  const float u = r.centroid.dot(map.cameraRight), ou = o.centroid.dot(map.cameraRight);
  switch (c) {
  case PartCue::Top: return o.zTop > r.zTop + 0.003f;
  case PartCue::Bottom: return o.id != map.bodyRegion && o.zMedian < r.zMedian - 0.003f;
  case PartCue::Left: return ou < u - kSideTie;
  default: return ou > u + kSideTie;
  }
}

/// A place word ranks a region among its rivals only, the regions that match the rest of the
/// description about as well as the best one: "the right drawer" is the rightmost of the
/// drawers' handles, not the rightmost thing in view. 1 for the first, 1/2 for the second ...;
/// 0 for a region that is no rival. Its own pieces (its assembly, what is mounted on it: a knob
/// on a lid) do not come before it.
double rivalRank(PartCue c, const PartRegion& r, const PartRegionMap& map, const std::vector<double>& own, double best) {
  if (own[std::size_t(r.id)] < best - kRivalMargin) return 0.0;
  int better = 0;
  for (const auto& o : map.regions) {
    if (o.id == r.id || own[std::size_t(o.id)] < best - kRivalMargin || o.host == r.id) continue;
    if (std::find(r.assembly.begin(), r.assembly.end(), o.id) != r.assembly.end()) continue;
    if (before(c, o, r, map)) ++better;
  }
  return std::pow(0.5, better);
}

} // namespace

std::vector<double> scorePartRegions(const PartQuery& q, const PartRegionMap& map) {
  // A door, drawer or lid said to be grasped by a handle (or a knob ...) where no piece in view
  // stands out for a hand to take (a microwave's door with none on it) is the door itself: the
  // large part, without the piece's shape.
  if (kLargeParts.count(q.head) && graspedByAPiece(q) && !aPieceStandsOut(q, map)) {
    PartQuery whole = q;
    auto& p = whole.positive;
    p.erase(std::remove_if(p.begin(), p.end(),
                           [](PartCue c) {
                             return c == PartCue::Elongated || c == PartCue::Compact || c == PartCue::Mounted ||
                                    c == PartCue::Small || c == PartCue::Large;
                           }),
            p.end());
    p.push_back(PartCue::Large);
    return scorePartRegions(whole, map);
  }
  std::size_t total = 0;
  for (const auto& o : map.regions) total += o.pixels;
  std::vector<double> s(map.regions.size());
  double best = -1e9;
  const int body = bodyFor(q, map);
  for (const auto& r : map.regions) best = std::max(best, s[std::size_t(r.id)] = ownScore(q, r, map, total, body));
  const std::vector<double> own = s;
  for (const auto& r : map.regions) {
    for (PartCue c : q.positive)
      if (isPlaceCue(c) && rankedAmongRivals(q, c)) s[std::size_t(r.id)] += weight(c) * rivalRank(c, r, map, own, best);
    for (PartCue c : q.negative)
      if (isPlaceCue(c) && rankedAmongRivals(q, c)) s[std::size_t(r.id)] -= weight(c) * rivalRank(c, r, map, own, best);
  }
  return s;
}

double scorePartRegion(const PartQuery& q, const PartRegion& r, const PartRegionMap& map) {
  return scorePartRegions(q, map)[std::size_t(r.id)];
}

} // namespace adarpg
