#pragma once
/// Replies of a language model kept on disk, keyed by a hash of the request body, so that an
/// experiment with a real model can be repeated exactly and without the network: `record`
/// saves every reply, `replay` answers from the files alone. A file holds the request (with
/// images replaced by their size and hash) and the reply; never a header, never a key.
#include <optional>
#include <string>

namespace adarpg {

enum class LlmMode { Live, Record, Replay };
const char* toString(LlmMode m);
/// "live", "record" or "replay"; throws adarpg::Error("config", ...) otherwise.
LlmMode parseLlmMode(const std::string& name);

class ResponseStore {
public:
  explicit ResponseStore(std::string dir);
  const std::string& dir() const { return dir_; }

  /// SHA-256 (hex) of the exact request body.
  static std::string keyOf(const std::string& requestBody);
  std::string pathOf(const std::string& key) const;

  /// The stored reply body for `key`; nullopt when there is none. Throws LlmError(Store)
  /// for a file that exists but cannot be read.
  std::optional<std::string> load(const std::string& key, const std::string& stage) const;
  /// Writes the reply atomically (a temporary file renamed). Throws LlmError(Store).
  void save(const std::string& key, const std::string& requestBody, const std::string& replyBody,
            const std::string& stage) const;

private:
  std::string dir_;
};

} // namespace adarpg
