#pragma once
/// Help > Keyboard shortcuts: every action of the window that has a shortcut, with its keys.
#include <QDialog>

class QTableWidget;

namespace adarpg::widgets {

class ShortcutsDialog : public QDialog {
  Q_OBJECT
public:
  /// Lists the actions found under `window` (menus, toolbars, docks).
  explicit ShortcutsDialog(QWidget* window, QWidget* parent = nullptr);
  int rowCount() const;
  /// The keys shown for the action whose text (without '&') is `text`; empty when absent.
  QString keysOf(const QString& text) const;

private:
  QTableWidget* table_ = nullptr;
};

} // namespace adarpg::widgets
