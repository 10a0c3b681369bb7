#include "widgets/measure/EventLoopProbe.h"

#include "widgets/session/EpisodeSession.h"
#include "widgets/measure/ThreadCpuTime.h"

namespace adarpg::widgets {

EventLoopProbe::EventLoopProbe(EpisodeSession& session, QObject* parent) : QObject(parent), session_(session) {
  timer_.setInterval(5);
  connect(&timer_, &QTimer::timeout, this, &EventLoopProbe::tick);
  clock_.start();
  lastCpu_ = threadCpuMs();
  lastWait_ = threadRunQueueWaitMs();
  timer_.start();
}

void EventLoopProbe::tick() {
  const double now = clock_.nsecsElapsed() / 1e6, cpu = threadCpuMs(), wait = threadRunQueueWaitMs();
  const bool busy = session_.busy();
  if (busy && wasBusy_) {
    const double gap = now - last_;
    busyMs_ += gap;
    if (gap > 50) ++over50_;
    // After the window's first second (its first exposes, the first repaints into a fresh
    // shared-memory image), what an operator sees while the episode runs on.
    if (last_ >= 1000 && gap > longestSettled_) longestSettled_ = gap;
    if (gap > longest_) {
      longest_ = gap;
      longestCpu_ = cpu - lastCpu_;
      longestWait_ = wait - lastWait_;
      longestAt_ = last_;
    }
  }
  wasBusy_ = busy;
  last_ = now;
  lastCpu_ = cpu;
  lastWait_ = wait;
}

QJsonObject EventLoopProbe::report() const {
  return {{"longest_gap_ms", longest_},
          {"longest_gap_gui_cpu_ms", longestCpu_},
          {"longest_gap_run_queue_ms", longestWait_},
          {"longest_gap_at_ms", longestAt_},
          {"longest_gap_after_first_second_ms", longestSettled_},
          {"gaps_over_50ms", over50_},
          {"busy_ms", busyMs_}};
}

} // namespace adarpg::widgets
