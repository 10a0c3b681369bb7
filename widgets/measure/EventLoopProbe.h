#pragma once
/// A measurement of GUI-thread stalls while the episode works: a 5 ms timer on the GUI thread
/// notes every wait between two of its ticks. A long wait is either the GUI thread busy with
/// work (its own CPU time over the wait is close to the wait) or the thread starved of a core
/// by other processes (its run-queue wait is large), or blocked (on the X server, a lock);
/// the CPU time and the run-queue wait are kept to tell them apart.
#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QTimer>

namespace adarpg::widgets {

class EpisodeSession;

class EventLoopProbe : public QObject {
  Q_OBJECT
public:
  explicit EventLoopProbe(EpisodeSession& session, QObject* parent = nullptr);

  double longestGapMs() const { return longest_; }
  /// {longest_gap_ms, longest_gap_gui_cpu_ms, longest_gap_run_queue_ms,
  /// longest_gap_at_ms (its start, from the probe's start), longest_gap_after_first_second_ms,
  /// gaps_over_50ms, busy_ms}
  QJsonObject report() const;

private:
  void tick();

  EpisodeSession& session_;
  QTimer timer_;
  QElapsedTimer clock_;
  double last_ = 0, lastCpu_ = 0, lastWait_ = 0;
  double longest_ = 0, longestCpu_ = 0, longestWait_ = 0, longestAt_ = 0, longestSettled_ = 0, busyMs_ = 0;
  int over50_ = 0;
  bool wasBusy_ = false;
};

} // namespace adarpg::widgets
