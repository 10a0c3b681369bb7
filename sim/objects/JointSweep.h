#pragma once
/// A part's joint moved through its range without physics, to find where the links it carries
/// would run into the table under the object: what `object check` reports before an episode
/// finds out (a drop-down door of a cabinet standing on the table meets it part way down).
/// Internal to adarpg_sim (it sees the World).
#include <vector>

namespace adarpg::sim {

class World;
struct Body;

/// One way of a joint's range that runs into the table.
struct SweepContact {
  double to = 0;      ///< the limit this way
  double meetsAt = 0; ///< first position where the moving links sink kMeetDepth deeper than at the start
  double deepest = 0; ///< the deepest they sink, from the start to `to` (m, beyond the start's)
  double halfway = 0; ///< ... from the start to halfway to `to`
};

/// How far the links must sink into the table (m) beyond where they stand at the start to
/// count as running into it: a contact the solver stops the part at (a door is blocked on the
/// first millimetre it would sink into the table).
constexpr double kMeetDepth = 0.0005;

/// Moves the joint of `body` whose child link is `jointLink` from `start` to `lower` and to
/// `upper` in small steps (at most 2 degrees or 5 mm), testing the links it carries against
/// the table. Every joint and collider is put back as it was. Returns one entry per way that
/// meets the table, none where both are clear.
std::vector<SweepContact> sweepJoint(World& world, Body& body, int jointLink, double lower, double upper, double start,
                                     bool revolute);

} // namespace adarpg::sim
