#include "reactions/RecordFolderReaction.h"

#include "session/EpisodeSession.h"
#include "episode/EpisodeFolder.h"

#include <QAction>
#include <QFileDialog>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>
#include <optional>

namespace adarpg::widgets {
namespace {

/// The outcome of a read or write on the pool thread.
struct FolderResult {
  std::optional<EpisodeRecord> record;
  QString error;
};

} // namespace

RecordFolderReaction::RecordFolderReaction(EpisodeSession& session, QWidget* dialogParent)
    : QObject(dialogParent), session_(session), dialogParent_(dialogParent) {
  open_ = new QAction(this);
  open_->setObjectName(QStringLiteral("actionOpenFolder"));
  open_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_O));
  save_ = new QAction(this);
  save_->setObjectName(QStringLiteral("actionSaveFolder"));
  save_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_S));
  connect(open_, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(dialogParent_, tr("Open episode folder"));
    if (!dir.isEmpty()) openFolder(dir);
  });
  connect(save_, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getSaveFileName(dialogParent_, tr("Save episode folder"), QString(), QString(),
                                                     nullptr, QFileDialog::ShowDirsOnly);
    if (!dir.isEmpty()) saveFolder(dir);
  });
  retranslate();
  updateState();
}

void RecordFolderReaction::setBusy(bool busy) {
  busy_ = busy;
  updateState();
  Q_EMIT busyChanged(busy);
}

void RecordFolderReaction::openFolder(const QString& dir) {
  if (busy_ || held_ || session_.busy()) { // a stage running would then overwrite what was read
    Q_EMIT errorOccurred(QStringLiteral("record"), tr("%1 was not opened: wait until the running work is done").arg(dir));
    return;
  }
  setBusy(true);
  auto* watcher = new QFutureWatcher<FolderResult>(this);
  connect(watcher, &QFutureWatcher<FolderResult>::finished, this, [this, watcher, dir] {
    const FolderResult r = watcher->result();
    watcher->deleteLater();
    setBusy(false);
    if (!r.record) return Q_EMIT errorOccurred(QStringLiteral("record"), r.error);
    session_.showLoaded(*r.record);
    Q_EMIT opened(dir);
  });
  watcher->setFuture(QtConcurrent::run([path = dir.toStdString()] {
    FolderResult r;
    try {
      r.record = readEpisodeFolder(path);
    } catch (const std::exception& e) {
      r.error = QString::fromUtf8(e.what());
    }
    return r;
  }));
}

void RecordFolderReaction::saveFolder(const QString& dir) {
  if (busy_) return;
  if (!session_.hasRecord()) {
    Q_EMIT errorOccurred(QStringLiteral("record"), tr("there is no episode to save"));
    return;
  }
  setBusy(true);
  auto* watcher = new QFutureWatcher<FolderResult>(this);
  connect(watcher, &QFutureWatcher<FolderResult>::finished, this, [this, watcher, dir] {
    const FolderResult r = watcher->result();
    watcher->deleteLater();
    setBusy(false);
    if (!r.error.isEmpty()) return Q_EMIT errorOccurred(QStringLiteral("record"), r.error);
    Q_EMIT saved(dir);
  });
  // A copy: the session's record may change while the folder is written.
  watcher->setFuture(QtConcurrent::run([rec = session_.record(), path = dir.toStdString()] {
    FolderResult r;
    try {
      writeEpisodeFolder(rec, path);
    } catch (const std::exception& e) {
      r.error = QString::fromUtf8(e.what());
    }
    return r;
  }));
}

void RecordFolderReaction::setHeld(bool held) {
  held_ = held;
  updateState();
}

void RecordFolderReaction::updateState() {
  open_->setEnabled(!busy_ && !held_ && !session_.busy());
  save_->setEnabled(!busy_ && !session_.busy() && session_.hasRecord());
}

void RecordFolderReaction::retranslate() {
  open_->setText(tr("&Open episode folder…"));
  save_->setText(tr("&Save episode folder…"));
}

} // namespace adarpg::widgets
