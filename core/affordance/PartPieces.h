#pragma once
/// A declared part link may hold several disjoint pieces (a pot's two fixed handles on
/// opposite sides of its body). The annotation algorithm finds one centre per part, which on
/// such a link falls between the pieces, in empty space: each piece is annotated as a part
/// of its own instead.
#include "core/affordance/LabelledPart.h"

#include <vector>

namespace adarpg {

/// The pieces of `part.cloud` (Euclidean clusters, points closer than `gap` metres joined;
/// pieces of fewer than `minPoints` points dropped), each with the link's box pose and its
/// local box cut across the surface to the piece's extent (its extent along the surface
/// normal, and so the declared surface plane, stay the link's). Labels and part masks are
/// not copied: annotate each piece. Only clusters that reach the affordance surface (within the
/// annotation band) are pieces: a cluster off it (a back plate the camera sees apart from its
/// knob) joins the nearest one that does. A cloud in one piece comes back whole.
/// `pieceOf` (optional) receives, per point of `part.cloud`, its piece's index or -1.
std::vector<LabelledPart> splitIntoPieces(const LabelledPart& part, float gap = 0.01f, std::size_t minPoints = 20,
                                          std::vector<int>* pieceOf = nullptr);

} // namespace adarpg
