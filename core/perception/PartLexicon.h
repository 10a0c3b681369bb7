#pragma once
/// The documented lexicon that turns a part description into geometric cues and scores the
/// candidate part regions against it (docs/perception.md, "Embedded perception").
///
/// The target is the first part noun of the description ("lid handle": the last noun of that
/// run, "handle"). Cues come from the words around it up to the end of its sentence: height
/// (upper, top, lower, below, base), shape (handle, lever, bar: elongated; knob, cap, button,
/// switch, dial: compact), size (small, short, large), protruding (sticks out), orientation
/// (vertical, horizontal), the main body (body, barrel, holder, pot) and colour words, each cue
/// once however often it is said. A cue
/// after "not", "ignore", "instead of" ... up to the next comma counts against a region.
/// After a preposition (of, on, below, than ...) only height words count: "below the round
/// knob" says "lower", not "round". A body word after "on" or "to" ("the handle on the pot
/// body") says the target is mounted on the body's outside: protruding, counted twice.
/// A part one grasps on a surface (handle, knob, lever, bar, dial, grip) stands in front of
/// that surface (`PartRegion::standoff`), unless it is said to be on the body (it stands out of
/// the body's side then, which the camera may see in profile). Every part noun but door, drawer and lid names a
/// hand-sized part, and so does a door, drawer or lid said to be grasped by one ("the left door, a
/// handle"; a door's or drawer's piece stands out of the front, a panel longer than itself): a
/// region much longer than a hand (an edge strip of a door) is none, and none
/// rests on the table (a drip tray or a base does). A button or switch is raised out of its
/// panel; a lid is the large top part, a cap is on top; a drawer's handle runs across it. Left and right (as the
/// camera sees them) rank a region among its rivals, and so do heights for a door, drawer or lid
/// (PartScoring.cpp).
#include "core/perception/PartRegions.h"

#include <string>
#include <vector>

namespace adarpg {

enum class PartCue {
  Top,
  Bottom,
  Elongated,
  Compact,
  Small,
  Large,
  Body,
  Protruding,
  Vertical,
  Horizontal,
  Mounted,
  Raised,
  Left,
  Right,
  Red,
  Orange,
  Yellow,
  Green,
  Blue,
  Purple,
  White,
  Black,
  Grey,
  Dark,
  Bright
};
const char* toString(PartCue c);
/// Left and right (as the camera sees them).
inline bool isSideCue(PartCue c) { return c == PartCue::Left || c == PartCue::Right; }
/// A place word: a height or a side. After a preposition only these say something of the
/// target ("below the round knob" says "lower", not "round").
inline bool isPlaceCue(PartCue c) { return c == PartCue::Top || c == PartCue::Bottom || isSideCue(c); }

/// What a description asks for.
struct PartQuery {
  std::string head;              ///< the target's part noun, e.g. "handle"; empty for none
  std::vector<PartCue> positive; ///< cues of the target
  std::vector<PartCue> negative; ///< cues of what the description rules out
  bool generic() const { return head.empty() && positive.empty(); }
};

PartQuery parsePartQuery(const std::string& description);

/// How well `region` matches `query` (higher is better; comparable within one frame).
double scorePartRegion(const PartQuery& query, const PartRegion& region, const PartRegionMap& map);
/// Every region's score, by region id (one pass: a place word ranks each region among the others).
std::vector<double> scorePartRegions(const PartQuery& query, const PartRegionMap& map);

} // namespace adarpg
