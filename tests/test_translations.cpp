// The console ships Simplified Chinese: every string of the catalogue is translated, and the
// embedded translation changes what the toolbar shows.
#include <QFile>
#include <QRegularExpression>
#include <QTranslator>
#include <QtTest>

class TestTranslations : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void embeddedChineseTranslatesTheToolbar() {
    QTranslator t;
    QVERIFY(t.load(QLocale(QStringLiteral("zh_CN")), QStringLiteral("adarpg"), QStringLiteral("_"),
                   QStringLiteral(":/i18n")));
    QCOMPARE(t.translate("adarpg::widgets::EpisodeToolBar", "Step"), QString::fromUtf8("单步"));
    QCOMPARE(t.translate("adarpg::widgets::MainWindow", "AdaRPG Console"), QString::fromUtf8("AdaRPG 控制台"));
    // Texts made outside a QObject (the timeline's look-back) and the reasoning panel's costs.
    QCOMPARE(t.translate("adarpg::widgets::EpisodeMoment", "Call %1, line %2: %3 returned %4 in %5 ms"),
             QString::fromUtf8("第 %1 次调用，第 %2 行：%3 返回 %4，用时 %5 毫秒"));
    QCOMPARE(t.translate("adarpg::widgets::ReasoningPanel", "offline, no tokens"), QString::fromUtf8("离线，无词元"));
    QCOMPARE(t.translate("adarpg::widgets::PolicyPanel", "Revert to generated").isEmpty(), false);
  }

  void catalogueHasNoUnfinishedEntries() {
    QFile ts(qEnvironmentVariable("ADARPG_SOURCE_DIR") + "/translations/adarpg_zh_CN.ts");
    QVERIFY(ts.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(ts.readAll());
    QVERIFY(text.count(QStringLiteral("<source>")) > 50);
    QCOMPARE(text.count(QStringLiteral("type=\"unfinished\"")), 0);
  }
};

QTEST_GUILESS_MAIN(TestTranslations)
#include "test_translations.moc"
