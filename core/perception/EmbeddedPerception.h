#pragma once
/// The embedded perception backend: geometric part proposals scored against the description
/// with a documented lexicon, and box-prompted mask refinement over the same regions. No
/// download, no GPU, no learned model: a stand-in for GroundingDINO + SAM, named
/// "embedded-geometric" in every output. It reads rgb, depth, K and the camera pose only.
#include "core/perception/Grounding.h"
#include "core/perception/PartRegions.h"

#include <memory>
#include <mutex>

namespace adarpg {

/// Remembers the part regions of the last frame, so that grounding and then segmenting one
/// frame splits it once. Shared by the grounder and segmenter made together.
class PartRegionCache {
public:
  explicit PartRegionCache(PartRegionParams params = {}) : params_(params) {}
  std::shared_ptr<const PartRegionMap> regionsOf(const Frame& frame);

private:
  PartRegionParams params_;
  std::mutex mutex_;
  std::size_t key_ = 0;
  std::shared_ptr<const PartRegionMap> last_;
};

/// Every candidate region as a box, best match of the text first; the phrase is the text's
/// part noun ("handle"), or "object part" when the text names none.
class EmbeddedGrounder : public Grounder {
public:
  explicit EmbeddedGrounder(std::shared_ptr<PartRegionCache> cache);
  std::string name() const override { return "embedded-geometric"; }
  std::vector<Box> ground(const Frame& frame, const std::string& text) override;

private:
  std::shared_ptr<PartRegionCache> cache_;
};

/// The region that best explains the box (its own box matching the prompt box), joined by
/// regions lying wholly inside the box when that explains the box better; clipped to it.
class EmbeddedSegmenter : public Segmenter {
public:
  explicit EmbeddedSegmenter(std::shared_ptr<PartRegionCache> cache);
  std::string name() const override { return "embedded-geometric"; }
  Mask segment(const Frame& frame, const Box& box) override;

private:
  std::shared_ptr<PartRegionCache> cache_;
};

} // namespace adarpg
