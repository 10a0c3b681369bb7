#pragma once
/// What the console's session is busy with, in one place, for the actions that must wait for
/// it: a request of the episode thread, a record folder being read or written, backends being
/// made. Each is set by whoever does that work (EpisodeSession, RecordFolderReaction,
/// SettingsReaction); the reactions and the toolbar read them and follow `changed`.
#include <QObject>

namespace adarpg::widgets {

class SessionActivity : public QObject {
  Q_OBJECT
public:
  /// The kinds of work that hold actions back.
  enum class Work {
    Episode,  ///< a request sent to the episode thread has not finished
    Folder,   ///< a record folder is being read or written
    Backends, ///< the backends of new settings are being made
  };

  explicit SessionActivity(QObject* parent = nullptr) : QObject(parent) {}

  bool busy(Work work) const { return busy_[index(work)]; }
  /// Nothing may start: a run started meanwhile would be overwritten by the folder being read,
  /// or would take the backends being replaced.
  bool startsNothing() const { return busy(Work::Episode) || busy(Work::Folder) || busy(Work::Backends); }
  /// A live episode or a loaded record is shown: there is something to save and re-run.
  bool hasRecord() const { return hasRecord_; }

  void setBusy(Work work, bool busy);
  void setHasRecord(bool has);

Q_SIGNALS:
  /// Any of the above changed.
  void changed();

private:
  static constexpr int index(Work w) { return static_cast<int>(w); }

  bool busy_[3] = {false, false, false};
  bool hasRecord_ = false;
};

} // namespace adarpg::widgets
