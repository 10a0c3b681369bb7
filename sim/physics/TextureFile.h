#pragma once
/// Texture images named by mesh materials (`map_Kd`): PNG or JPEG, read through Qt's
/// QImageReader (VTK 9.1's PNG reader crashes on a truncated file), and kept while the
/// process runs, like the meshes.
#include "core/geometry/TriangleMesh.h"

#include <cstdint>
#include <memory>
#include <string>

namespace adarpg::sim {

constexpr std::uint64_t kMaxTextureFileBytes = std::uint64_t(64) << 20;
constexpr std::int64_t kMaxTexturePixels = std::int64_t(4096) * 4096;

/// Reads the texture at `path`. Throws adarpg::Error("object", ...) naming the file when it is
/// not a regular file, is over kMaxTextureFileBytes, is not a PNG or JPEG image, declares more
/// than kMaxTexturePixels or cannot be decoded.
std::shared_ptr<const MeshTexture> loadTexture(const std::string& path);

} // namespace adarpg::sim
