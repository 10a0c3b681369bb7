#pragma once
/// Captured RGB-D frames on disk (docs/frames.md): the frame folder (rgb.png, depth.png,
/// camera.json) and the TUM / Open3D pair layouts, read into the Frame every perception stage
/// takes.
#include "core/geometry/Camera.h"

#include <string>

namespace adarpg {

/// Reads the frame folder `dir`: rgb.png (8-bit colour), depth.png (16-bit, in camera.json's
/// depth_unit), camera.json (width, height, fx, fy, cx, cy, depth_unit, optional T_world_cam
/// and distortion). Or a TUM / Open3D pair folder: rgb/ and depth/ with matching file names
/// (the first pair, or TUM's rgb.txt/depth.txt first lines), with its camera.json beside them
/// (depth factor 5000 for TUM unless camera.json says otherwise). Throws
/// adarpg::Error("frame", ...) naming the file and what is wrong: missing, unreadable, depth
/// of another size than the colour image, NaN or non-positive intrinsics, an unknown unit.
Frame readFrameFolder(const std::string& dir);

/// Writes `f` as a frame folder (depth in millimetres). Throws adarpg::Error("frame", ...).
void writeFrameFolder(const Frame& f, const std::string& dir);

} // namespace adarpg
