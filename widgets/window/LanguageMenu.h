#pragma once
/// The console's interface language. One translator for the whole application, installed by
/// installLanguage() at start-up and switched at run time from the Language menu; every view
/// retranslates itself on QEvent::LanguageChange.
#include <QMenu>

namespace adarpg::widgets {

/// Installs the embedded translation for `locale` (English, the source language, needs none).
/// Returns false when there is no translation for it (the interface stays in English).
bool installLanguage(const QLocale& locale);
/// "en" or "zh_CN": the language installLanguage() last chose.
QString currentLanguage();

class LanguageMenu : public QMenu {
  Q_OBJECT
public:
  explicit LanguageMenu(QWidget* parent = nullptr);

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
  QAction* english_ = nullptr;
  QAction* chinese_ = nullptr;
};

} // namespace adarpg::widgets
