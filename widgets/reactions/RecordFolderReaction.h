#pragma once
/// File > Open episode folder (Ctrl+O) and Save episode folder (Ctrl+S): record folders as
/// EpisodeFolder.h writes and reads them. Reading and writing run on a pool thread, so the
/// window never waits on the disk; failures are reported through errorOccurred (the log panel),
/// never by a modal box.
#include "episode/Episode.h"

#include <QObject>
#include <QString>

class QAction;
class QWidget;

namespace adarpg::widgets {

class EpisodeSession;

class RecordFolderReaction : public QObject {
  Q_OBJECT
public:
  /// `dialogParent` parents the folder choosers.
  RecordFolderReaction(EpisodeSession& session, QWidget* dialogParent);

  QAction* openAction() const { return open_; }
  QAction* saveAction() const { return save_; }
  /// True while a folder is being read or written.
  bool busy() const { return busy_; }

  /// Reads `dir` and shows its record in place of the live episode (no dialog).
  void openFolder(const QString& dir);
  /// Writes the shown record to `dir` (no dialog); an existing folder is replaced atomically.
  void saveFolder(const QString& dir);

  void updateState();
  /// While held (backends being made) no folder is opened: the episode waiting for those
  /// backends would replace it.
  void setHeld(bool held);
  void retranslate();

Q_SIGNALS:
  void opened(const QString& dir);
  void saved(const QString& dir);
  void errorOccurred(const QString& stage, const QString& message);
  void busyChanged(bool busy);

private:
  void setBusy(bool busy);

  EpisodeSession& session_;
  QWidget* dialogParent_ = nullptr;
  QAction* open_ = nullptr;
  QAction* save_ = nullptr;
  bool busy_ = false;
  bool held_ = false;
};

} // namespace adarpg::widgets
