#pragma once
/// A binary mask over the pixels of a frame: what a segmenter gives and back-projection reads.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace adarpg {

/// A binary mask the size of the frame.
struct Mask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> data; ///< 0 or 1 per pixel, row-major
  double score = 0;
  /// Number of pixels set.
  std::size_t count() const;
};

} // namespace adarpg
