#include "widgets/session/JobThread.h"

#include <QThread>

namespace adarpg::widgets {

JobThread::JobThread(QObject* parent) : QObject(parent) {}

JobThread::~JobThread() {
  stop();
  delete thread_; // finished: the queued clean-up would never come
}

bool JobThread::start(const QString& name, Work work) {
  if (thread_) return false;
  cancelled_ = std::make_shared<std::atomic<bool>>(false);
  thread_ = QThread::create([work = std::move(work), flag = cancelled_] { work(*flag); });
  thread_->setObjectName(name);
  connect(thread_, &QThread::finished, this, [this] {
    thread_->deleteLater();
    thread_ = nullptr;
    Q_EMIT ended();
  });
  thread_->start();
  return true;
}

void JobThread::cancel() {
  if (cancelled_) *cancelled_ = true;
}

void JobThread::stop() {
  if (!thread_) return;
  cancel();
  thread_->wait();
}

} // namespace adarpg::widgets
