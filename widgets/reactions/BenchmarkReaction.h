#pragma once
/// File > Open benchmark result (Ctrl+B): reads a result of `adarpg bench --json` and shows it
/// in a BenchmarkPanel window beside the console (not modal). A file that is not a result is
/// reported through errorOccurred (the log panel).
#include <QObject>

class QAction;
class QDialog;
class QWidget;

namespace adarpg::widgets {

class BenchmarkPanel;

class BenchmarkReaction : public QObject {
  Q_OBJECT
public:
  explicit BenchmarkReaction(QWidget* dialogParent);
  QAction* action() const { return action_; }
  /// Reads `path` and shows it (no file dialog); false when it could not be read.
  bool openResult(const QString& path);
  /// The window's panel, once a result has been shown (else null).
  BenchmarkPanel* panel() const { return panel_; }
  void retranslate();

Q_SIGNALS:
  void errorOccurred(const QString& stage, const QString& message);

private:
  QWidget* dialogParent_ = nullptr;
  QAction* action_ = nullptr;
  QDialog* window_ = nullptr;
  BenchmarkPanel* panel_ = nullptr;
};

} // namespace adarpg::widgets
