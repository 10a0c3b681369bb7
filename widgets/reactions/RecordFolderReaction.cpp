#include "widgets/reactions/RecordFolderReaction.h"

#include "widgets/session/EpisodeSession.h"
#include "widgets/session/SessionActivity.h"
#include "core/episode/EpisodeFolder.h"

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
    : Reaction("actionOpenFolder", QKeySequence(Qt::CTRL | Qt::Key_O), dialogParent, &session.activity()),
      session_(session) {
  save_ = addAction("actionSaveFolder", QKeySequence(Qt::CTRL | Qt::Key_S));
  connect(save_, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getSaveFileName(this->dialogParent(), tr("Save episode folder"), QString(),
                                                     QString(), nullptr, QFileDialog::ShowDirsOnly);
    if (!dir.isEmpty()) saveFolder(dir);
  });
  retranslate();
  updateState();
}

void RecordFolderReaction::act() {
  const QString dir = QFileDialog::getExistingDirectory(dialogParent(), tr("Open episode folder"));
  if (!dir.isEmpty()) openFolder(dir);
}

bool RecordFolderReaction::busy() const { return activity().busy(SessionActivity::Work::Folder); }

bool RecordFolderReaction::mayAct() const {
  using Work = SessionActivity::Work;
  return !activity().busy(Work::Folder) && !activity().busy(Work::Backends) && !activity().busy(Work::Episode);
}

bool RecordFolderReaction::maySave() const {
  using Work = SessionActivity::Work;
  return !activity().busy(Work::Folder) && !activity().busy(Work::Episode) && activity().hasRecord();
}

void RecordFolderReaction::setBusy(bool busy) {
  session_.activity().setBusy(SessionActivity::Work::Folder, busy);
  Q_EMIT busyChanged(busy);
}

void RecordFolderReaction::openFolder(const QString& dir) {
  if (!mayAct()) {
    Q_EMIT errorOccurred(QStringLiteral("record"),
                         tr("%1 was not opened: wait until the running work is done").arg(dir));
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
  if (busy()) return;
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

void RecordFolderReaction::updateState() {
  Reaction::updateState();
  save_->setEnabled(maySave());
}

void RecordFolderReaction::retranslate() {
  action()->setText(tr("&Open episode folder…"));
  save_->setText(tr("&Save episode folder…"));
}

} // namespace adarpg::widgets
