#pragma once
/// The depth image as a picture: metres mapped through a colour map (OpenCV's Turbo, near is
/// blue, far is red) between the nearest and farthest valid readings, and pixels without a
/// reading (NaN, infinite or not positive) drawn as a grey checkerboard, so "no depth" never
/// looks like a depth. Plain data in, QImage out: it runs on any thread.
#include <QColor>
#include <QImage>

#include <vector>

namespace adarpg::widgets {

struct DepthColouring {
  QImage image;    ///< width x height, RGB32; null when the depth does not match the size
  float nearM = 0; ///< the colour map's ends, metres (0 and 0 when no pixel has depth)
  float farM = 0;
  int missing = 0; ///< pixels without a reading
  int valid = 0;   ///< pixels with one

  /// The colour map's colour of `depthM` (clamped to [nearM, farM]).
  QColor colourOf(float depthM) const;
  /// A vertical colour bar, `height` pixels tall (far at the top), for the scale.
  static QImage scaleBar(int width, int height);
  /// The two greys of the "no depth" checkerboard, and its tile size in image pixels.
  static QColor missingDark();
  static QColor missingLight();
  static constexpr int kMissingTile = 4;
  /// True for a depth value that counts as a reading.
  static bool isValid(float depthM);
};

/// Colours `depth` (row-major, `width` x `height`, metres).
DepthColouring colourDepth(const std::vector<float>& depth, int width, int height);

} // namespace adarpg::widgets
