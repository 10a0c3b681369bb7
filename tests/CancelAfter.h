#pragma once
// A cancel flag that a thread of its own raises after a delay, for tests that cancel work which
// is waiting (a request no server answers, a retry's back-off).
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>

class CancelAfter {
public:
  explicit CancelAfter(std::chrono::milliseconds delay)
      : flag_(std::make_shared<std::atomic<bool>>(false)), thread_([f = flag_, delay] {
          std::this_thread::sleep_for(delay);
          *f = true;
        }) {}
  ~CancelAfter() { thread_.join(); }
  CancelAfter(const CancelAfter&) = delete;
  CancelAfter& operator=(const CancelAfter&) = delete;

  /// The cancel to hand over: true once the delay has passed.
  std::function<bool()> cancelled() const {
    return [f = flag_] { return f->load(); };
  }

private:
  std::shared_ptr<std::atomic<bool>> flag_;
  std::thread thread_;
};
