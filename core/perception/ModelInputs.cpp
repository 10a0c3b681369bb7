#include "core/perception/ModelInputs.h"

#include <algorithm>
#include <cmath>

namespace adarpg {

ResizedSize samResize(int width, int height, int longSide) {
  const double scale = double(longSide) / std::max(width, height);
  ResizedSize r;
  r.width = int(width * scale + 0.5);
  r.height = int(height * scale + 0.5);
  r.sx = double(r.width) / width;
  r.sy = double(r.height) / height;
  return r;
}

ResizedSize groundingDinoResize(int width, int height, int shortSide, int maxSide) {
  double size = shortSide;
  const double lo = std::min(width, height), hi = std::max(width, height);
  if (maxSide > 0 && hi / lo * size > maxSide) size = std::round(maxSide * lo / hi);
  ResizedSize r;
  if ((width <= height && width == int(size)) || (height <= width && height == int(size))) {
    r.width = width, r.height = height;
  } else if (width < height) {
    r.width = int(size);
    r.height = int(size * height / width);
  } else {
    r.height = int(size);
    r.width = int(size * width / height);
  }
  r.sx = double(r.width) / width;
  r.sy = double(r.height) / height;
  return r;
}

Box toResizedFrame(const Box& box, const ResizedSize& r) {
  Box b = box;
  b.x0 *= r.sx, b.x1 *= r.sx;
  b.y0 *= r.sy, b.y1 *= r.sy;
  return b;
}

Box boxFromNormalisedCxcywh(double cx, double cy, double w, double h, int width, int height) {
  Box b;
  b.x0 = std::clamp((cx - w / 2) * width, 0.0, double(width));
  b.x1 = std::clamp((cx + w / 2) * width, 0.0, double(width));
  b.y0 = std::clamp((cy - h / 2) * height, 0.0, double(height));
  b.y1 = std::clamp((cy + h / 2) * height, 0.0, double(height));
  return b;
}

} // namespace adarpg
