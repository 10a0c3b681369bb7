#pragma once
/// Errors that a stage raises: a message a user can act on, naming the stage.
#include <stdexcept>
#include <string>

namespace adarpg {

class Error : public std::runtime_error {
public:
  Error(std::string stage, const std::string& message) : std::runtime_error(message), stage_(std::move(stage)) {}
  /// The pipeline stage (or component) that failed, e.g. "segment".
  const std::string& stage() const { return stage_; }

private:
  std::string stage_;
};

} // namespace adarpg
