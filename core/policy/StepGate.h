#pragma once
/// Step mode for a running policy: before each skill call the runner asks the gate, which
/// lets the call through at once, holds it until the operator steps (reporting the call and
/// its line while it waits), or refuses it, which cancels the policy. Thread-safe: the
/// runner waits on its thread, the console steps from the GUI thread.
#include "core/policy/PolicyRunner.h"

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>

namespace adarpg {

class StepGate {
public:
  enum class Decision { Proceed, Cancel };

  /// On: every call waits for step(). Turning it off lets a waiting call go.
  void setStepping(bool on);
  bool stepping() const;
  /// Lets the waiting call (or, if none waits, the next one) go.
  void step();
  /// Refuses the waiting call and every later one, until reset().
  void cancel();
  /// Clears a cancel and any unused steps (for a new run).
  void reset();

  /// Called on the runner's thread when a call starts waiting (the console shows its line).
  void setWaitingObserver(std::function<void(const SkillCall&)> observer);
  /// The call now waiting for the operator, if any.
  std::optional<SkillCall> waiting() const;

  /// Runner side. Returns at once unless stepping; `cancelled` (the handler's own flag) is
  /// polled while waiting.
  Decision pass(const SkillCall& call, const std::function<bool()>& cancelled);

private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool stepping_ = false;
  bool cancelled_ = false;
  int steps_ = 0;
  std::optional<SkillCall> waiting_;
  std::function<void(const SkillCall&)> observer_;
};

} // namespace adarpg
