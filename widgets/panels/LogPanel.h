#pragma once
/// The episode log: failures with their stage, the policy's own log lines and notes about
/// edits, time-stamped. Failures from loops are shown here, never in a modal dialog.
#include <QPlainTextEdit>

namespace adarpg::widgets {

class LogPanel : public QPlainTextEdit {
  Q_OBJECT
public:
  explicit LogPanel(QWidget* parent = nullptr);

public Q_SLOTS:
  void appendError(const QString& stage, const QString& message);
  void appendInfo(const QString& stage, const QString& message);

private:
  void appendLine(const QString& stage, const QString& message, bool error);
};

} // namespace adarpg::widgets
