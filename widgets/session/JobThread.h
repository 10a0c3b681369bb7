#pragma once
/// The thread of one long job of the console (a training, a comparison of weights): one run at
/// a time, a stop flag the work polls, ended() on the owner's thread once the work has
/// returned. The owner calls stop() first in its destructor, before what the work refers to is
/// gone.
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>

class QThread;

namespace adarpg::widgets {

class JobThread : public QObject {
  Q_OBJECT
public:
  /// The work, given the flag cancel() raises.
  using Work = std::function<void(const std::atomic<bool>& cancelled)>;

  explicit JobThread(QObject* parent = nullptr);
  ~JobThread() override;

  /// Runs `work` on a new thread named `name`; false while a run is going on.
  bool start(const QString& name, Work work);
  /// Raises the flag the running work polls.
  void cancel();
  /// cancel(), then waits for the work to return.
  void stop();
  bool running() const { return thread_ != nullptr; }

Q_SIGNALS:
  /// The work returned (on this object's thread); running() is false again.
  void ended();

private:
  QThread* thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancelled_;
};

} // namespace adarpg::widgets
