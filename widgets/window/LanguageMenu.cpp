#include "widgets/window/LanguageMenu.h"

#include "widgets/session/SettingsKeys.h"

#include <QActionGroup>
#include <QCoreApplication>
#include <QEvent>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace adarpg::widgets {
namespace {

QTranslator*& translator() {
  static QTranslator* t = nullptr;
  return t;
}
// Qt's own strings (the buttons of standard dialogs, the file dialog), where Debian's
// qt6-translations-l10n put them; without them those stay English.
QTranslator*& qtTranslator() {
  static QTranslator* t = nullptr;
  return t;
}
QString& language() {
  static QString l = QStringLiteral("en");
  return l;
}

} // namespace

bool installLanguage(const QLocale& locale) {
  for (QTranslator** slot : {&translator(), &qtTranslator()})
    if (QTranslator* old = *slot) {
      QCoreApplication::removeTranslator(old);
      delete old;
      *slot = nullptr;
    }
  language() = QStringLiteral("en");
  if (locale.language() == QLocale::English || locale.language() == QLocale::C) {
    // Nothing installed: tell the views anyway, so a switch back to English retranslates.
    QEvent change(QEvent::LanguageChange);
    QCoreApplication::sendEvent(QCoreApplication::instance(), &change);
    return true;
  }
  auto* t = new QTranslator;
  if (!t->load(locale, QStringLiteral("adarpg"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
    delete t;
    return false;
  }
  auto* qt = new QTranslator;
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt);
    qtTranslator() = qt;
  } else {
    delete qt;
  }
  QCoreApplication::installTranslator(t); // posts LanguageChange to every widget
  translator() = t;
  language() = locale.name();
  return true;
}

QString currentLanguage() { return language(); }

LanguageMenu::LanguageMenu(QWidget* parent) : QMenu(parent) {
  setObjectName(QStringLiteral("languageMenu"));
  auto* group = new QActionGroup(this);
  english_ = addAction(QStringLiteral("English"));
  english_->setObjectName(QStringLiteral("actionLanguageEnglish"));
  chinese_ = addAction(QString::fromUtf8("简体中文"));
  chinese_->setObjectName(QStringLiteral("actionLanguageChinese"));
  for (QAction* a : {english_, chinese_}) {
    a->setCheckable(true);
    group->addAction(a);
  }
  const auto choose = [](const QString& name) {
    installLanguage(QLocale(name));
    QSettings().setValue(settings::kLanguage, name);
  };
  connect(english_, &QAction::triggered, this, [choose] { choose(QStringLiteral("en")); });
  connect(chinese_, &QAction::triggered, this, [choose] { choose(QStringLiteral("zh_CN")); });
  retranslate();
}

void LanguageMenu::retranslate() {
  setTitle(tr("&Language"));
  // Each language is named in itself, as language menus do; only the check mark follows.
  (currentLanguage().startsWith(QLatin1String("zh")) ? chinese_ : english_)->setChecked(true);
}

void LanguageMenu::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QMenu::changeEvent(event);
}

} // namespace adarpg::widgets
