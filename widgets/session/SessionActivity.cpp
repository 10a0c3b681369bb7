#include "widgets/session/SessionActivity.h"

namespace adarpg::widgets {

void SessionActivity::setBusy(Work work, bool busy) {
  if (busy_[index(work)] == busy) return;
  busy_[index(work)] = busy;
  Q_EMIT changed();
}

void SessionActivity::setHasRecord(bool has) {
  if (hasRecord_ == has) return;
  hasRecord_ = has;
  Q_EMIT changed();
}

} // namespace adarpg::widgets
