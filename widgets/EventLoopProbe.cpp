#include "EventLoopProbe.h"

#include "EpisodeSession.h"
#include "ThreadCpuTime.h"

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
    if (gap > longest_) {
      longest_ = gap;
      longestCpu_ = cpu - lastCpu_;
      longestWait_ = wait - lastWait_;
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
          {"gaps_over_50ms", over50_},
          {"busy_ms", busyMs_}};
}

} // namespace adarpg::widgets
