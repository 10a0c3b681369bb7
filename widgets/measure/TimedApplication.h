#pragma once
/// The console's QApplication, which can time every event the GUI thread delivers: a
/// measurement (`--report-timing`) of what holds the event loop up, by receiver and event
/// type. Off by default; then notify() only forwards.
#include <QApplication>
#include <QElapsedTimer>
#include <QJsonArray>

#include <vector>

namespace adarpg::widgets {

class TimedApplication : public QApplication {
public:
  TimedApplication(int& argc, char** argv);

  void setTiming(bool on) { timing_ = on; }
  /// The slowest top-level events so far: [{ms, gui_cpu_ms, receiver, event}], slowest
  /// first; gui_cpu_ms is the GUI thread's own CPU time in it (the rest it waited).
  QJsonArray slowestEvents(int count = 8) const;

protected:
  bool notify(QObject* receiver, QEvent* event) override;

private:
  struct Slow {
    double ms;
    double cpuMs;
    double waitMs; ///< runnable but waiting for a core
    QString receiver;
    int type;
  };
  bool timing_ = false;
  int depth_ = 0;
  std::vector<Slow> slow_;
};

} // namespace adarpg::widgets
