#pragma once
/// The header of a mesh file checked against the file's size before VTK reads it: VTK's
/// readers allocate what a header declares and read without checking for the end, so a PLY
/// declaring ten million faces over two lines frees memory twice, and one declaring 4e9
/// vertices throws from inside the reader.
#include <cstdint>
#include <string>

namespace adarpg::sim {

/// Throws adarpg::Error("object", "<path>: ...") unless the file of `size` bytes whose first
/// bytes are `head` can hold what its header declares: a PLY header's element counts and
/// property sizes (binary: the exact minimum of bytes; ASCII: two characters a number), a
/// binary STL's triangle count (84 + 50 per triangle must be its size). `ext` is the lower-case
/// suffix ("ply", "stl"; others pass).
void checkMeshHeader(const std::string& path, const std::string& ext, const std::string& head, std::uint64_t size);

/// How many bytes of a mesh file checkMeshHeader() needs to see (a PLY header is rarely over a
/// few hundred bytes; a longer one is refused).
constexpr std::size_t kMeshHeadBytes = 64 * 1024;

} // namespace adarpg::sim
