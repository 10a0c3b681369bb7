#pragma once
/// Pinhole camera model and the RGB-D frame that every perception stage reads.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace adarpg {

/// Pinhole intrinsics in pixels; pixel (u, v) has its centre at (u + 0.5, v + 0.5).
struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

/// A ground-truth label of a rendered link (simulation only, used by oracle backends).
struct LinkLabel {
  std::int32_t id = -1;
  std::string name; ///< "object/link", e.g. "bottle/cap"
};

/// One RGB-D capture. Camera frame follows the OpenCV convention: x right, y down, z forward.
struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;     ///< row-major, top row first, 3 bytes a pixel
  std::vector<float> depth;          ///< metres along the optical axis; NaN where nothing was hit
  std::vector<std::int32_t> linkIds; ///< simulation only: link id per pixel, -1 for background
  std::vector<LinkLabel> labels;     ///< simulation only: what each link id is
  /// 1 where the robot's own body is seen: its model drawn at its measured joint angles from
  /// the calibrated camera (a self-filter, as a real arm's URDF gives it). Empty where no model
  /// of the robot is drawn; perception leaves these pixels out of the scene.
  std::vector<std::uint8_t> selfMask;
  Intrinsics K;
  Eigen::Isometry3d T_world_cam = Eigen::Isometry3d::Identity();

  bool hasGroundTruth() const { return !linkIds.empty(); }
  /// Id of the first label whose name ends with `suffix` (e.g. "/cap"), or -1.
  std::int32_t linkIdOf(const std::string& suffix) const;
};

} // namespace adarpg
