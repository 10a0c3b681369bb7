#include "common/FileRead.h"
#include "common/Error.h"

#include <QFile>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace adarpg {
namespace {

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// The refusal of anything but a regular file of at most `maxBytes`, or empty.
std::string refusal(const struct stat& st, std::uint64_t maxBytes, const std::string& what) {
  // Only a regular file has an end that a read reaches; a FIFO or a device may never have one.
  if (!S_ISREG(st.st_mode))
    return "is " + kindOf(st.st_mode) + ", not a regular file: " + what + " is read only from a regular file no larger than " +
           byteSize(maxBytes);
  if (std::uint64_t(st.st_size) > maxBytes)
    return "is " + byteSize(std::uint64_t(st.st_size)) + ", larger than the " + byteSize(maxBytes) + " limit for " + what;
  return {};
}

/// Closes the descriptor on every way out.
/// Embedded resources (":/...") are part of the binary: read through Qt, bounded all the same.
bool isResource(const std::string& path) { return path.rfind(":/", 0) == 0; }

std::string readResource(const std::string& path, std::uint64_t maxBytes, const std::string& what,
                         const std::string& stage) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) throw Error(stage, "cannot read " + path + ": " + f.errorString().toStdString());
  if (std::uint64_t(f.size()) > maxBytes)
    throw Error(stage, "cannot read " + path + ": is " + byteSize(std::uint64_t(f.size())) + ", larger than the " +
                           byteSize(maxBytes) + " limit for " + what);
  return f.readAll().toStdString();
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

} // namespace

std::string byteSize(std::uint64_t bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  double v = double(bytes);
  while (v >= 1024 && u < 4) {
    v /= 1024;
    ++u;
  }
  char text[32];
  if (u == 0 || v == double(std::uint64_t(v)))
    std::snprintf(text, sizeof text, "%llu %s", static_cast<unsigned long long>(v), units[u]);
  else
    std::snprintf(text, sizeof text, "%.1f %s", v, units[u]);
  return text;
}

std::uint64_t checkRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& what,
                               const std::string& stage) {
  if (isResource(path)) return std::uint64_t(readResource(path, maxBytes, what, stage).size());
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(stage, "cannot read " + path + ": " + std::strerror(errno));
  const std::string why = refusal(st, maxBytes, what);
  if (!why.empty()) throw Error(stage, "cannot read " + path + ": " + why);
  return std::uint64_t(st.st_size);
}

namespace {

/// Opens and reads at most `most` bytes of the file checkRegularFile() accepts; `*size` gets
/// its size as fstat() gives it.
std::string readStart(const std::string& path, std::uint64_t maxBytes, std::uint64_t most, const std::string& what,
                      const std::string& stage, std::uint64_t* size) {
  checkRegularFile(path, maxBytes, what, stage);
  // O_NONBLOCK: opening a FIFO swapped in after the check returns at once instead of waiting
  // for a writer; fstat() then refuses it.
  const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (f.fd < 0) throw Error(stage, "cannot read " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw Error(stage, "cannot read " + path + ": " + std::strerror(errno));
  const std::string why = refusal(st, maxBytes, what);
  if (!why.empty()) throw Error(stage, "cannot read " + path + ": " + why);
  if (size) *size = std::uint64_t(st.st_size);
  std::string bytes(std::size_t(std::min<std::uint64_t>(most, std::uint64_t(st.st_size))), '\0');
  std::size_t have = 0;
  for (;;) {
    if (have == bytes.size()) { // a file that grew since fstat(): room for the bound and one more
      if (have >= most) break;
      bytes.resize(std::size_t(std::min<std::uint64_t>(most, std::max<std::uint64_t>(have * 2, 4096))));
    }
    const ssize_t n = ::read(f.fd, bytes.data() + have, bytes.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(stage, "cannot read " + path + ": " + std::strerror(errno));
    if (n == 0) break;
    have += std::size_t(n);
  }
  bytes.resize(have);
  return bytes;
}

} // namespace

std::string readRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& what,
                            const std::string& stage) {
  if (isResource(path)) return readResource(path, maxBytes, what, stage);
  std::string bytes = readStart(path, maxBytes, maxBytes + 1, what, stage, nullptr);
  if (bytes.size() > maxBytes)
    throw Error(stage, "cannot read " + path + ": it grew over the " + byteSize(maxBytes) + " limit for " + what + " while read");
  return bytes;
}

std::string readRegularFileStart(const std::string& path, std::uint64_t maxBytes, std::size_t startBytes,
                                 const std::string& what, const std::string& stage, std::uint64_t* size) {
  if (isResource(path)) {
    std::string bytes = readResource(path, maxBytes, what, stage);
    if (size) *size = bytes.size();
    return bytes.substr(0, startBytes);
  }
  return readStart(path, maxBytes, startBytes, what, stage, size);
}

bool pathExists(const std::string& path) {
  if (isResource(path)) return QFile::exists(QString::fromStdString(path));
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

} // namespace adarpg
