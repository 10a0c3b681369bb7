#pragma once
/// Image-size arithmetic of the SAM and GroundingDINO input transforms, and the mapping of
/// their outputs back to the original image, without torch (so tests and users can check it).
#include "core/perception/Grounding.h"

namespace adarpg {

/// The size an image is resized to before padding or batching, and the scale factors.
struct ResizedSize {
  int width = 0, height = 0;
  double sx = 1, sy = 1; ///< resized / original, per axis (they differ by rounding)
};

/// SAM's ResizeLongestSide: the longer side becomes `longSide`, the other is scaled by the
/// same factor and rounded to the nearest integer (640x480 -> 1024x768).
ResizedSize samResize(int width, int height, int longSide = 1024);

/// GroundingDINO's RandomResize([shortSide], max_size=maxSide) at inference: the shorter side
/// becomes `shortSide` unless the longer one would then exceed `maxSide`, in which case the
/// longer side becomes about `maxSide`; the other side is truncated, as the official
/// get_size_with_aspect_ratio does (640x480 -> 1066x800).
ResizedSize groundingDinoResize(int width, int height, int shortSide = 800, int maxSide = 1333);

/// A box given as a point in the original image mapped into the resized frame (SAM's
/// apply_coords): x * sx, y * sy.
Box toResizedFrame(const Box& box, const ResizedSize& r);

/// A normalised (cx, cy, w, h) box of an image `width` x `height` in pixels, clipped to it.
Box boxFromNormalisedCxcywh(double cx, double cy, double w, double h, int width, int height);

} // namespace adarpg
