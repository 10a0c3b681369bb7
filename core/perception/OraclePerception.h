#pragma once
/// Oracle grounding and segmentation from the simulator's per-pixel link ids.
/// Not a perception model: it reads ground truth, and says so in its name.
#include "core/perception/Grounding.h"

namespace adarpg {

/// Maps the words of a part description to a declared link and returns that link's box.
class OracleGrounder : public Grounder {
public:
  std::string name() const override { return "oracle"; }
  std::vector<Box> ground(const Frame& frame, const std::string& text) override;
};

/// Returns the pixels inside the box that belong to the link filling most of it.
class OracleSegmenter : public Segmenter {
public:
  std::string name() const override { return "oracle"; }
  Mask segment(const Frame& frame, const Box& box) override;
};

} // namespace adarpg
