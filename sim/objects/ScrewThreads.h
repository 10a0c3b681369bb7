#pragma once
/// The threads of screw caps in URDF models. PartNet-Mobility models a screw cap as two joints
/// in a row on one axis, a slide and a turn, with a link between them that has nothing of its
/// own: left free, the slide lets the cap ride up out of the fingers that close on it, onto the
/// neck below. A real cap is held on its thread until it has been unscrewed. Internal to
/// sim/objects.
#include "sim/objects/ObjectDescription.h"

#include <string>
#include <vector>

namespace adarpg::sim {

/// A slide held by the thread of the turn next to it.
struct ScrewThread {
  std::string slide; ///< the prismatic joint
  std::string turn;  ///< the revolute or continuous joint on the same axis
  /// +1 or -1: the sign of the turn's motion that unscrews, a right-hand thread's turn about
  /// the direction the slide opens in (its longer way from the start).
  double unscrew = 1;
};

/// The screw pairs of `model` (`links` as read, starts and limits applied): a prismatic and a
/// revolute or continuous joint, one the parent of the link that has no visual and no collision
/// and whose only child joint is the other, with axes within 5 degrees of parallel. A slide
/// that one of `declared` acts on is left out: the file says what holds it.
std::vector<ScrewThread> screwThreads(const urdf::ModelInterface& model, const std::vector<LinkSpec>& links,
                                      const std::vector<Rule>& declared);

/// The latched lock that holds `thread`'s slide at its start until its turn has gone `turns`
/// full turns the way that unscrews from `links`' start position.
Rule threadLock(const ScrewThread& thread, const std::vector<LinkSpec>& links, double turns);

} // namespace adarpg::sim
