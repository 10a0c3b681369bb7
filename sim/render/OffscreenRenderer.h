#pragma once
/// Headless RGB-D rendering with VTK on a Mesa surfaceless EGL context (no X server).
#include "core/geometry/Camera.h"
#include "sim/render/Visuals.h"
#include <functional>
#include <memory>
#include <vector>

namespace adarpg::sim {

class OffscreenRenderer {
public:
  /// Creates the EGL context and the VTK pipeline. Throws adarpg::Error("camera", ...) with the
  /// EGL error when no context can be made.
  OffscreenRenderer(int width = 640, int height = 480);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Replaces the drawn links.
  void setLinks(const std::vector<VisualLink>& links);
  /// Look-at camera pose; `verticalFovDeg` is the full vertical field of view.
  void setView(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
               double verticalFovDeg);
  /// A calibrated camera instead: pinhole intrinsics `K` (pixels; any principal point, fx may
  /// differ from fy) and its pose in the world, OpenCV axes (x right, y down, z forward). Frames
  /// rendered then carry this K and pose. Throws adarpg::Error("camera", ...) for a K of another
  /// size than the renderer's or non-positive focal lengths.
  void setCamera(const Intrinsics& K, const Eigen::Isometry3d& T_world_cam);
  /// Renders with each link at `linkPose(id)` (world frame) and returns RGB, metric depth
  /// (NaN for background), link ids (-1 background), labels, intrinsics and T_world_cam.
  Frame render(const std::function<Eigen::Isometry3d(std::int32_t)>& linkPose);

private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace adarpg::sim
