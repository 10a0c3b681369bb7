#pragma once
/// Reading files that may be hostile: only regular files (never a FIFO, a device or a
/// folder, which could hang the reader or feed it forever), and none over a bound per kind,
/// checked before a byte is read. Paths starting ":/" are the binary's embedded resources,
/// read through Qt under the same bounds.
#include <cstddef>
#include <cstdint>
#include <string>

namespace adarpg {

/// Bounds per kind of file: far above any real file of that kind, far below what the
/// process could hold.
constexpr std::uint64_t kMaxJsonFileBytes = std::uint64_t(64) << 20;     ///< records, object files, results
constexpr std::uint64_t kMaxTextFileBytes = std::uint64_t(16) << 20;     ///< prompts, URDF, vocabularies
constexpr std::uint64_t kMaxPolicyFileBytes = std::uint64_t(1) << 20;    ///< generated Python policies
constexpr std::uint64_t kMaxCloudFileBytes = std::uint64_t(1) << 30;     ///< PLY / PCD point clouds
constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t(1) << 30;      ///< OBJ / STL / PLY meshes
constexpr std::uint64_t kMaxImageFileBytes = std::uint64_t(256) << 20;   ///< PNG images
constexpr std::uint64_t kMaxWeightsFileBytes = std::uint64_t(2) << 30;   ///< TorchScript / libtorch weights

/// A size in words, "64 MiB".
std::string byteSize(std::uint64_t bytes);

/// Throws Error(stage, "cannot read <path>: <why>") unless `path` (symbolic links followed) is a regular
/// file of at most `maxBytes`; `what` names the kind in the message ("a record manifest").
/// Returns the size. For libraries that open the file themselves: prefer readRegularFile().
std::uint64_t checkRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& what,
                               const std::string& stage);

/// The whole of `path`, under the same conditions as checkRegularFile(). The file is opened
/// without blocking, so a FIFO put in its place after the check cannot hang the read, and is
/// checked again once open; at most `maxBytes` + 1 bytes are ever read, so a file that grows
/// meanwhile is refused too.
std::string readRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& what,
                            const std::string& stage);

/// The first `startBytes` of `path` (fewer when it is shorter), under the same conditions as
/// readRegularFile(); `*size` gets the file's size. For checking a header before a library
/// reads the file.
std::string readRegularFileStart(const std::string& path, std::uint64_t maxBytes, std::size_t startBytes,
                                 const std::string& what, const std::string& stage, std::uint64_t* size);

/// True when `path` names anything (a file, a folder, a FIFO, a dangling link): for readers
/// to which an absent file is a normal case but a present one must be read or refused.
bool pathExists(const std::string& path);

} // namespace adarpg
