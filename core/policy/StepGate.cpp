#include "core/policy/StepGate.h"

#include <chrono>

namespace adarpg {

void StepGate::setStepping(bool on) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stepping_ = on;
    if (!on) steps_ = 0;
  }
  changed_.notify_all();
}

bool StepGate::stepping() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stepping_;
}

void StepGate::step() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++steps_;
  }
  changed_.notify_all();
}

void StepGate::cancel() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
  }
  changed_.notify_all();
}

void StepGate::reset() {
  const std::lock_guard<std::mutex> lock(mutex_);
  cancelled_ = false;
  steps_ = 0;
}

void StepGate::setWaitingObserver(std::function<void(const SkillCall&)> observer) {
  const std::lock_guard<std::mutex> lock(mutex_);
  observer_ = std::move(observer);
}

std::optional<SkillCall> StepGate::waiting() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return waiting_;
}

StepGate::Decision StepGate::pass(const SkillCall& call, const std::function<bool()>& cancelled) {
  std::function<void(const SkillCall&)> observer;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (cancelled_) return Decision::Cancel;
    if (!stepping_) return Decision::Proceed;
    if (steps_ > 0) {
      --steps_;
      return Decision::Proceed;
    }
    waiting_ = call;
    observer = observer_;
  }
  if (observer) observer(call); // outside the lock: the observer may call back into the gate
  for (;;) {
    const bool handlerCancelled = cancelled && cancelled(); // polled unlocked: it cannot notify us
    std::unique_lock<std::mutex> lock(mutex_);
    if (cancelled_ || handlerCancelled) {
      waiting_.reset();
      return Decision::Cancel;
    }
    if (!stepping_ || steps_ > 0) {
      if (stepping_) --steps_;
      waiting_.reset();
      return Decision::Proceed;
    }
    changed_.wait_for(lock, std::chrono::milliseconds(50), [this] { return cancelled_ || !stepping_ || steps_ > 0; });
  }
}

} // namespace adarpg
