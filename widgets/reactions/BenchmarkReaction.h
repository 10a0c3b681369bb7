#pragma once
/// File > Open benchmark result (Ctrl+B): reads a result of `adarpg bench --json` and shows it
/// in a BenchmarkPanel window beside the console (not modal). A file that is not a result is
/// reported through errorOccurred (the log panel).
#include "widgets/reactions/Reaction.h"

class QDialog;

namespace adarpg::widgets {

class BenchmarkPanel;

/// It never waits: reading a result touches no episode.
class BenchmarkReaction : public Reaction {
  Q_OBJECT
public:
  explicit BenchmarkReaction(QWidget* dialogParent);
  /// Reads `path` and shows it (no file dialog); false when it could not be read.
  bool openResult(const QString& path);
  /// The window's panel, once a result has been shown (else null).
  BenchmarkPanel* panel() const { return panel_; }
  void retranslate() override;

Q_SIGNALS:
  void errorOccurred(const QString& stage, const QString& message);

protected:
  /// Asks for a result file and shows it.
  void act() override;

private:
  QDialog* window_ = nullptr;
  BenchmarkPanel* panel_ = nullptr;
};

} // namespace adarpg::widgets
