#include "widgets/views/DepthColouring.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adarpg::widgets {
namespace {

/// The colour map of 8-bit levels, as RGB (OpenCV writes BGR).
QRgb turbo(std::uint8_t level) {
  static const std::vector<QRgb> table = [] {
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
    cv::Mat bgr;
    cv::applyColorMap(ramp, bgr, cv::COLORMAP_TURBO);
    std::vector<QRgb> t(256);
    for (int i = 0; i < 256; ++i) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(0, i);
      t[static_cast<std::size_t>(i)] = qRgb(c[2], c[1], c[0]);
    }
    return t;
  }();
  return table[level];
}

std::uint8_t levelOf(float d, float nearM, float farM) {
  if (!(farM > nearM)) return 128;
  const float t = std::clamp((d - nearM) / (farM - nearM), 0.f, 1.f);
  return static_cast<std::uint8_t>(std::lround(t * 255.f));
}

} // namespace

bool DepthColouring::isValid(float d) { return std::isfinite(d) && d > 0; }

QColor DepthColouring::missingDark() { return QColor(72, 72, 72); }
QColor DepthColouring::missingLight() { return QColor(112, 112, 112); }

QColor DepthColouring::colourOf(float depthM) const { return QColor(turbo(levelOf(depthM, nearM, farM))); }

QImage DepthColouring::scaleBar(int width, int height) {
  QImage bar(std::max(1, width), std::max(1, height), QImage::Format_RGB32);
  for (int y = 0; y < bar.height(); ++y) {
    const double t = bar.height() > 1 ? 1.0 - double(y) / (bar.height() - 1) : 0.5;
    auto* line = reinterpret_cast<QRgb*>(bar.scanLine(y));
    std::fill(line, line + bar.width(), turbo(static_cast<std::uint8_t>(std::lround(t * 255))));
  }
  return bar;
}

DepthColouring colourDepth(const std::vector<float>& depth, int width, int height) {
  DepthColouring out;
  if (width <= 0 || height <= 0 || depth.size() != static_cast<std::size_t>(width) * height) return out;
  // The range of the valid readings. (cv::minMaxLoc would count NaN; a masked pass does not.)
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (float d : depth)
    if (DepthColouring::isValid(d)) {
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      ++out.valid;
    }
  out.missing = static_cast<int>(depth.size()) - out.valid;
  if (out.valid > 0) {
    out.nearM = lo;
    out.farM = hi;
  }
  out.image = QImage(width, height, QImage::Format_RGB32);
  const QRgb dark = DepthColouring::missingDark().rgb(), light = DepthColouring::missingLight().rgb();
  for (int v = 0; v < height; ++v) {
    auto* line = reinterpret_cast<QRgb*>(out.image.scanLine(v));
    const float* src = depth.data() + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u) {
      const float d = src[u];
      if (DepthColouring::isValid(d))
        line[u] = turbo(levelOf(d, out.nearM, out.farM));
      else
        line[u] = ((u / DepthColouring::kMissingTile + v / DepthColouring::kMissingTile) & 1) ? light : dark;
    }
  }
  return out;
}

} // namespace adarpg::widgets
