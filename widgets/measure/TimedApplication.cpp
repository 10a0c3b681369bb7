#include "widgets/measure/TimedApplication.h"
#include "widgets/measure/ThreadCpuTime.h"

#include <QEvent>
#include <QJsonObject>
#include <QMetaEnum>
#include <QThread>

#include <algorithm>

namespace adarpg::widgets {

TimedApplication::TimedApplication(int& argc, char** argv) : QApplication(argc, argv) {}

bool TimedApplication::notify(QObject* receiver, QEvent* event) {
  // Only the GUI thread's outermost deliveries: nested ones are part of their caller's time.
  if (!timing_ || depth_ > 0 || QThread::currentThread() != thread()) return QApplication::notify(receiver, event);
  const int type = event->type();
  QString who = QString::fromLatin1(receiver->metaObject()->className());
  if (!receiver->objectName().isEmpty()) who += QLatin1Char('/') + receiver->objectName();
  QElapsedTimer t;
  t.start();
  const double cpu0 = threadCpuMs(), wait0 = threadRunQueueWaitMs();
  ++depth_;
  const bool result = QApplication::notify(receiver, event);
  --depth_;
  const double ms = t.nsecsElapsed() / 1e6;
  if (ms >= 5) {
    slow_.push_back({ms, threadCpuMs() - cpu0, threadRunQueueWaitMs() - wait0, who, type});
    if (slow_.size() > 256) {
      std::sort(slow_.begin(), slow_.end(), [](const Slow& a, const Slow& b) { return a.ms > b.ms; });
      slow_.resize(64);
    }
  }
  return result;
}

QJsonArray TimedApplication::slowestEvents(int count) const {
  std::vector<Slow> s = slow_;
  std::sort(s.begin(), s.end(), [](const Slow& a, const Slow& b) { return a.ms > b.ms; });
  QJsonArray out;
  const QMetaEnum types = QMetaEnum::fromType<QEvent::Type>();
  for (int i = 0; i < std::min<int>(count, int(s.size())); ++i) {
    const char* name = types.valueToKey(s[i].type);
    out.append(QJsonObject{{"ms", s[i].ms},
                           {"gui_cpu_ms", s[i].cpuMs},
                           {"run_queue_ms", s[i].waitMs},
                           {"receiver", s[i].receiver},
                           {"event", name ? QString::fromLatin1(name) : QString::number(s[i].type)}});
  }
  return out;
}

} // namespace adarpg::widgets
