#pragma once
/// The workbench's view of a part: a parallel projection about a focal point, kept on the GUI
/// thread so that the brush picks exactly the points drawn under the cursor (the VTK camera is
/// set from it), with no round trip to the render thread.
#include <Eigen/Geometry>
#include <QPointF>
#include <QSize>

#include <utility>

namespace adarpg::widgets {

struct AnnotationCamera {
  Eigen::Vector3f focal = Eigen::Vector3f::Zero();
  float azimuth = 0.6f;    ///< radians about +z
  float elevation = 0.5f;  ///< radians above the horizon
  float halfHeight = 0.1f; ///< world metres from the view's centre to its top edge

  /// Unit direction from the focal point toward the eye.
  Eigen::Vector3f back() const {
    return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
  }
  Eigen::Vector3f right() const { return Eigen::Vector3f::UnitZ().cross(back()).normalized(); }
  Eigen::Vector3f up() const { return back().cross(right()); }

  /// Widget pixel (origin top-left) of world point `p` in a view of `size`.
  QPointF project(const Eigen::Vector3f& p, const QSize& size) const {
    const Eigen::Vector3f d = p - focal;
    const float scale = float(size.height()) / (2 * halfHeight);
    return {size.width() / 2.0 + double(d.dot(right()) * scale), size.height() / 2.0 - double(d.dot(up()) * scale)};
  }

  /// The world ray through widget pixel `pixel` of a view of `size`: from the eye's plane (as
  /// far from the focal point as the VTK camera's eye) along the view direction.
  std::pair<Eigen::Vector3f, Eigen::Vector3f> ray(const QPointF& pixel, const QSize& size) const {
    const float scale = float(size.height()) / (2 * halfHeight);
    const float dx = float(pixel.x() - size.width() / 2.0) / scale, dy = float(size.height() / 2.0 - pixel.y()) / scale;
    return {focal + dx * right() + dy * up() + kEyeDistance * back(), -back()};
  }

  /// How far the eye stands back from the focal point (the VTK camera's position).
  static constexpr float kEyeDistance = 2.0f;

  /// Frames a box of `centre` and `radius`.
  void frame(const Eigen::Vector3f& centre, float radius) {
    focal = centre;
    halfHeight = std::max(radius * 1.2f, 0.005f);
  }
};

} // namespace adarpg::widgets
