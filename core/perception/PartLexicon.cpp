#include "core/perception/PartLexicon.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

namespace adarpg {
namespace {

using Cues = std::vector<PartCue>;

const std::map<std::string, Cues>& lexicon() {
  using C = PartCue;
  static const std::map<std::string, Cues> m = {
      {"top", {C::Top}},
      {"upper", {C::Top}},
      {"uppermost", {C::Top}},
      {"topmost", {C::Top}},
      {"highest", {C::Top}},
      {"above", {C::Top}},
      {"over", {C::Top}},
      {"atop", {C::Top}},
      {"left", {C::Left}},
      {"leftmost", {C::Left}},
      {"right", {C::Right}},
      {"rightmost", {C::Right}},
      {"bottom", {C::Bottom}},
      {"lower", {C::Bottom}},
      {"lowest", {C::Bottom}},
      {"below", {C::Bottom}},
      {"under", {C::Bottom}},
      {"underneath", {C::Bottom}},
      {"beneath", {C::Bottom}},
      {"base", {C::Bottom}},
      {"handle", {C::Elongated, C::Mounted}},
      {"lever", {C::Elongated, C::Mounted}},
      {"bar", {C::Elongated, C::Mounted}},
      {"stick", {C::Elongated}},
      {"grip", {C::Elongated, C::Mounted}},
      {"wand", {C::Elongated}},
      {"rod", {C::Elongated}},
      {"stem", {C::Elongated}},
      {"knob", {C::Compact, C::Mounted}},
      {"cap", {C::Compact}},
      {"button", {C::Compact, C::Small, C::Raised}},
      {"switch", {C::Compact, C::Small, C::Raised}},
      {"dial", {C::Compact, C::Mounted}},
      {"plug", {C::Compact}},
      {"stopper", {C::Compact}},
      {"round", {C::Compact}},
      {"circular", {C::Compact}},
      {"small", {C::Small}},
      {"little", {C::Small}},
      {"tiny", {C::Small}},
      {"short", {C::Small}},
      {"narrow", {C::Small}},
      {"thin", {C::Small}},
      {"large", {C::Large}},
      {"big", {C::Large}},
      {"wide", {C::Large}},
      {"main", {C::Large}},
      {"shade", {C::Large}},
      {"body", {C::Body}},
      {"barrel", {C::Body}},
      {"holder", {C::Body}},
      {"pot", {C::Body}},
      {"housing", {C::Body}},
      {"frame", {C::Body}},
      {"protruding", {C::Protruding}},
      {"sticks", {C::Protruding}},
      {"sticking", {C::Protruding}},
      {"projecting", {C::Protruding}},
      {"protrudes", {C::Protruding}},
      {"vertical", {C::Vertical}},
      {"upright", {C::Vertical}},
      {"horizontal", {C::Horizontal}},
      {"red", {C::Red}},
      {"orange", {C::Orange}},
      {"yellow", {C::Yellow}},
      {"green", {C::Green}},
      {"blue", {C::Blue}},
      {"purple", {C::Purple}},
      {"violet", {C::Purple}},
      {"white", {C::White}},
      {"black", {C::Black}},
      {"grey", {C::Grey}},
      {"gray", {C::Grey}},
      {"silver", {C::Grey}},
      {"dark", {C::Dark}},
      {"bright", {C::Bright}},
      {"light", {C::Bright}},
  };
  return m;
}

const std::set<std::string>& partNouns() {
  static const std::set<std::string> s = {"cap",   "lid",     "handle",  "knob", "button", "switch",
                                          "lever", "bar",     "dial",    "wand", "plug",   "latch",
                                          "grip",  "trigger", "stopper", "door", "drawer", "portafilter"};
  return s;
}
const std::set<std::string> kLargeParts = {"door", "drawer", "lid"};
/// What a part noun says of the part when it is the target: a lid closes the object from above
/// and is much of its top; a drawer runs across the front, and so does the handle it is pulled by.
const std::map<std::string, std::vector<PartCue>> kHeadCues = {{"lid", {PartCue::Top, PartCue::Large}},
                                                               {"drawer", {PartCue::Horizontal}}};
constexpr float kPartStandoff = 0.005f; // a region standing this far out of its surface is a part...
constexpr float kHandleReach = 0.06f;   // ... up to a handle's depth
constexpr double kRivalMargin = 0.5;    // regions scoring within this of the best are its rivals for left and right
const std::set<std::string> kNegators = {"not", "ignore", "except", "instead", "excluding", "avoid", "never", "nor"};
const std::set<std::string> kPrepositions = {"of",         "on",     "at",     "in",   "to",    "from",   "with",
                                             "near",       "beside", "behind", "than", "below", "under",  "beneath",
                                             "underneath", "above",  "over",   "by",   "for",   "across", "along"};
const std::set<std::string> kClauseStarts = {"that", "which", "who", "it", "and"};
const std::set<std::string> kDeterminers = {"the", "a", "an", "this", "its", "is"};

bool isSide(PartCue c) { return c == PartCue::Left || c == PartCue::Right; }
bool isHeight(PartCue c) { return c == PartCue::Top || c == PartCue::Bottom || isSide(c); }
bool isSentenceEnd(const std::string& t) { return t == "." || t == ";" || t == "!" || t == "?"; }
bool isClauseEnd(const std::string& t) { return t == "," || t == ":" || isSentenceEnd(t); }

std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::string w;
  auto flush = [&] {
    if (w.empty()) return;
    if (!lexicon().count(w) && !partNouns().count(w) && w.size() > 3 && w.back() == 's') {
      const std::string single = w.substr(0, w.size() - 1); // plural: "handles" -> "handle"
      if (lexicon().count(single) || partNouns().count(single)) w = single;
    }
    out.push_back(w);
    w.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isalpha(c))
      w += static_cast<char>(std::tolower(c));
    else if (c == '\'') { // "lamp's" -> "lamp"
      flush();
      while (i + 1 < text.size() && std::isalpha(static_cast<unsigned char>(text[i + 1]))) ++i;
    } else {
      flush();
      if (c == ',' || c == ':' || c == ';' || c == '.' || c == '!' || c == '?') out.emplace_back(1, char(c));
    }
  }
  flush();
  return out;
}

void addCues(const std::string& word, bool negated, bool reference, PartQuery& q) {
  auto it = lexicon().find(word);
  if (it == lexicon().end()) return;
  for (PartCue c : it->second) {
    if (reference && !isHeight(c)) continue; // "below the round knob": the knob's shape is not the target's
    (negated ? q.negative : q.positive).push_back(c);
  }
}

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
  case PartCue::Mounted: return clamp01(r.standoff / 0.025);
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

} // namespace

const char* toString(PartCue c) {
  static const char* names[] = {"top",        "bottom",   "elongated",  "compact", "small",  "large",  "body",
                                "protruding", "vertical", "horizontal", "mounted", "raised", "left",   "right",
                                "red",        "orange",   "yellow",     "green",   "blue",   "purple", "white",
                                "black",      "grey",     "dark",       "bright"};
  return names[static_cast<int>(c)];
}

PartQuery parsePartQuery(const std::string& description) {
  const std::vector<std::string> t = tokens(description);
  PartQuery q;
  // Negated stretches anywhere ("Ignore the robot arm and the bottle's body.") rule things out.
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!kNegators.count(t[i])) continue;
    for (std::size_t j = i + 1; j < t.size() && !isClauseEnd(t[j]); ++j) addCues(t[j], true, false, q);
  }
  std::size_t head = t.size();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (partNouns().count(t[i])) {
      head = i;
      while (head + 1 < t.size() && partNouns().count(t[head + 1])) ++head; // "lid handle" -> handle
      break;
    }
  if (head == t.size()) { // no part noun: the cues of the whole text, if any
    for (std::size_t i = 0; i < t.size(); ++i) addCues(t[i], false, false, q);
  } else {
    q.head = t[head];
    addCues(q.head, false, false, q);
    if (auto it = kHeadCues.find(q.head); it != kHeadCues.end())
      q.positive.insert(q.positive.end(), it->second.begin(), it->second.end());
    for (std::size_t i = head; i-- > 0 && !kDeterminers.count(t[i]) && !isClauseEnd(t[i]);)
      if (!partNouns().count(t[i])) addCues(t[i], false, false, q); // "the upper lid handle"
    bool negated = false, reference = false, mounted = false, onBody = false;
    for (std::size_t i = head + 1; i < t.size() && !isSentenceEnd(t[i]); ++i) {
      const std::string& w = t[i];
      if (isClauseEnd(w)) {
        negated = reference = mounted = false;
        continue;
      }
      if (kNegators.count(w)) {
        negated = true, reference = false;
        continue;
      }
      if (negated) continue; // counted with the other negated stretches
      if (kClauseStarts.count(w)) reference = false;
      if (kPrepositions.count(w)) {
        addCues(w, false, false, q); // "below X" says "lower"
        reference = true;
        mounted = w == "on" || w == "to";
        continue;
      }
      // "the handle on the pot body": mounted on the body's outside, so it stands out of it.
      // Said outright, so it counts twice the plain word "protruding".
      if (reference && mounted && lexicon().count(w) &&
          std::count(lexicon().at(w).begin(), lexicon().at(w).end(), PartCue::Body) > 0) {
        q.positive.insert(q.positive.end(), 2, PartCue::Protruding);
        mounted = false;
        onBody = true;
      }
      addCues(w, false, reference, q);
    }
    // It stands out of the body's side (radially), which the camera may see in profile: its
    // standoff toward the camera from the surface around it says nothing then.
    if (onBody) q.positive.erase(std::remove(q.positive.begin(), q.positive.end(), PartCue::Mounted), q.positive.end());
  }
  // A cue both wanted and ruled out ("the handle, not the fixed handles") decides nothing.
  std::set<PartCue> pos(q.positive.begin(), q.positive.end());
  q.negative.erase(std::remove_if(q.negative.begin(), q.negative.end(), [&](PartCue c) { return pos.count(c) > 0; }),
                   q.negative.end());
  return q;
}

namespace {

bool isPlace(PartCue c) { return isHeight(c); }

/// Left and right rank a region among its rivals; so do heights for a large part ("the top
/// drawer" is the highest of the drawers, not the cabinet's top panel), while "the cap on top"
/// of a bottle is the highest thing in view.
bool rankedAmongRivals(const PartQuery& q, PartCue c) {
  return isSide(c) || (isHeight(c) && kLargeParts.count(q.head) > 0);
}

/// The score of a region for the cues that describe it alone (not its place among others).
double ownScore(const PartQuery& q, const PartRegion& r, const PartRegionMap& map, std::size_t total) {
  const double frac = double(r.pixels) / double(std::max<std::size_t>(1, total));
  if (q.generic()) return frac; // nothing asked for: the most visible region
  double s = 0;
  for (PartCue c : q.positive)
    if (!isPlace(c) || !rankedAmongRivals(q, c)) s += weight(c) * cueScore(c, r, map);
  for (PartCue c : q.negative)
    if (!isPlace(c) || !rankedAmongRivals(q, c)) s -= weight(c) * cueScore(c, r, map);
  // A named part is a part, not the whole object; specks (slivers along a seam: few pixels,
  // drawn out) are no parts at all. A small round blob is: a microwave's release button,
  // 3 cm across, covers about 700 pixels, 0.4% of the object.
  if (!q.head.empty() && r.id != map.bodyRegion) s += 0.3;
  // What stands a handle's depth out of its surface is no seam, however few of the object's
  // pixels it covers (a drawer's handle on a large cabinet); a strip far in front of the
  // surface it is measured against (an edge seen over the tray below it) may still be one.
  const bool standsOut = r.standoff >= kPartStandoff && r.standoff <= kHandleReach;
  const bool few = double(r.pixels) < std::max(40.0, 0.005 * double(total)) && !standsOut;
  if (r.pixels < 40 || (few && r.elongation > 2.0)) s -= 2.0;
  // A hand-sized part is no longer than about 30 cm.
  if (!q.head.empty() && !kLargeParts.count(q.head)) s -= 2.0 * clamp01((r.extent - 0.3) / 0.15);
  // ... and stands clear of the table: what rests on it is a body, a base or a tray.
  if (!q.head.empty() && !kLargeParts.count(q.head)) s -= 1.5 * (1.0 - clamp01((r.zLow - 0.005) / 0.01));
  return s;
}

/// Whether o comes before r in the order a place word names (higher, lower, further left or
/// right as the camera sees it); heights within 3 mm and positions within 2 pixels are a tie.
bool before(PartCue c, const PartRegion& o, const PartRegion& r, const PartRegionMap& map) {
  const double u = 0.5 * (r.x0 + r.x1), ou = 0.5 * (o.x0 + o.x1);
  switch (c) {
  case PartCue::Top: return o.zTop > r.zTop + 0.003f;
  case PartCue::Bottom: return o.id != map.bodyRegion && o.zMedian < r.zMedian - 0.003f;
  case PartCue::Left: return ou < u - 2.0;
  default: return ou > u + 2.0;
  }
}

/// A place word ranks a region among its rivals only, the regions that match the rest of the
/// description about as well as the best one: "the right drawer" is the rightmost of the
/// drawers' handles, not the rightmost thing in view. 1 for the first, 1/2 for the second ...;
/// 0 for a region that is no rival. Its own pieces (its assembly, what is mounted on it) do
/// not come before it.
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
  std::size_t total = 0;
  for (const auto& o : map.regions) total += o.pixels;
  std::vector<double> s(map.regions.size());
  double best = -1e9;
  for (const auto& r : map.regions) best = std::max(best, s[std::size_t(r.id)] = ownScore(q, r, map, total));
  const std::vector<double> own = s;
  for (const auto& r : map.regions) {
    for (PartCue c : q.positive)
      if (isPlace(c) && rankedAmongRivals(q, c)) s[std::size_t(r.id)] += weight(c) * rivalRank(c, r, map, own, best);
    for (PartCue c : q.negative)
      if (isPlace(c) && rankedAmongRivals(q, c)) s[std::size_t(r.id)] -= weight(c) * rivalRank(c, r, map, own, best);
  }
  return s;
}

double scorePartRegion(const PartQuery& q, const PartRegion& r, const PartRegionMap& map) {
  return scorePartRegions(q, map)[std::size_t(r.id)];
}

} // namespace adarpg
