#pragma once
/// File > Open episode folder (Ctrl+O) and Save episode folder (Ctrl+S): record folders as
/// EpisodeFolder.h writes and reads them. Reading and writing run on a pool thread, so the
/// window never waits on the disk; failures are reported through errorOccurred (the log panel),
/// never by a modal box.
#include "core/episode/Episode.h"
#include "widgets/reactions/Reaction.h"

#include <QString>

namespace adarpg::widgets {

class EpisodeSession;

class RecordFolderReaction : public Reaction {
  Q_OBJECT
public:
  /// `dialogParent` parents the folder choosers.
  RecordFolderReaction(EpisodeSession& session, QWidget* dialogParent);

  QAction* openAction() const { return action(); }
  QAction* saveAction() const { return save_; }
  /// True while a folder is being read or written.
  bool busy() const;

  /// Reads `dir` and shows its record in place of the live episode (no dialog).
  void openFolder(const QString& dir);
  /// Writes the shown record to `dir` (no dialog); an existing folder is replaced atomically.
  void saveFolder(const QString& dir);

  void updateState() override;
  void retranslate() override;

Q_SIGNALS:
  void opened(const QString& dir);
  void saved(const QString& dir);
  void errorOccurred(const QString& stage, const QString& message);
  void busyChanged(bool busy);

protected:
  /// Asks for a folder and opens it.
  void act() override;
  /// Open waits for backends being made too: the episode waiting for those backends would
  /// replace the record read, as would a stage running.
  bool mayAct() const override;

private:
  bool maySave() const;
  void setBusy(bool busy);

  EpisodeSession& session_;
  QAction* save_ = nullptr;
};

} // namespace adarpg::widgets
