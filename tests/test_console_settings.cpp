// The console's settings and backends, widget tier (offscreen): stored and applied settings,
// backends made off the GUI thread, model files, new episodes with backends, the benchmark dialog,
// reverting code, the API key never stored, and the reasoning panel.
#include "tests/ConsoleFixture.h"
#include "widgets/views/AffordanceView.h"
#include "widgets/views/CameraView.h"
#include "widgets/session/EpisodeMoment.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/window/EpisodeStatusBar.h"
#include "widgets/window/MainWindow.h"
#include "widgets/panels/PolicyEditor.h"
#include "widgets/panels/PythonHighlighter.h"
#include "widgets/session/ConsoleSettings.h"
#include "widgets/reactions/RecordFolderReaction.h"
#include "widgets/dialogs/BenchmarkRunDialog.h"
#include "widgets/session/BenchmarkRunJob.h"
#include "widgets/panels/PolicyPanel.h"
#include "widgets/panels/ReasoningPanel.h"
#include "widgets/dialogs/SettingsDialog.h"
#include "tests/ApplySettings.h"
#include "widgets/reactions/SettingsReaction.h"
#include "widgets/views/SceneView.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/dialogs/ShortcutsDialog.h"
#include "widgets/views/VtkView.h"
#include "sim/SimScene.h"
#include "widgets/dialogs/NewEpisodeDialog.h"
#include "widgets/reactions/NewEpisodeReaction.h"
#include "widgets/panels/SkillCallsPanel.h"
#include "widgets/panels/StageListPanel.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/EpisodeFolder.h"
#include <QAction>
#include <map>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QSettings>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QImageReader>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QWheelEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QTextBlock>

using namespace adarpg;
using namespace adarpg::widgets;
using namespace adarpg::testfix;

class TestConsoleSettings : public QObject, protected ConsoleFixture {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase() { initSuite("test_console_settings"); }
  void init() {
    openWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void settingsAreStoredAndApplied() {
    SettingsReaction* reaction = window_->settingsReaction();
    QCOMPARE(find<QAction>("actionSettings")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Comma));
    BackendChoice choice;
    choice.grounder = "embedded";
    choice.llm.model = "llava";
    SkillParams params;
    params.scoreThreshold = 0.7;
    params.rotationStep = 20 * M_PI / 180;
    QVERIFY(applyAndWait(*reaction, choice, params));
    QSettings s;
    QCOMPARE(s.value(settings::kGrounder).toString(), QStringLiteral("embedded"));
    QCOMPARE(backendChoiceFrom(s).llm.model, std::string("llava"));
    QVERIFY(std::abs(skillParamsFrom(s).rotationStep - params.rotationStep) < 1e-9);
    QCOMPARE(window_->session().config().skills.scoreThreshold, 0.7);
    QCOMPARE(window_->affordanceView()->threshold(), 0.7);
    QVERIFY2(find<EpisodeStatusBar>("statusBar")->backendsText().contains("grounder: embedded"),
             qPrintable(find<EpisodeStatusBar>("statusBar")->backendsText()));

    // A backend this build cannot make: the choice is stored, the log says why, the
    // backends in use stay.
    choice.grounder = "torchscript";
    QVERIFY(!applyAndWait(*reaction, choice, params));
    QVERIFY2(logText().contains("error in settings") && logText().contains("torchscript"), qPrintable(logText()));
    QCOMPARE(QSettings().value(settings::kGrounder).toString(), QStringLiteral("torchscript"));
    QVERIFY(find<EpisodeStatusBar>("statusBar")->backendsText().contains("grounder: embedded"));
    QVERIFY(QApplication::activeModalWidget() == nullptr);
  }

  // Backends are made off the GUI thread (a TorchScript grounder loads for many seconds): the
  // window keeps drawing, nothing starts under them, and the episode waits for them to stand.
  void backendsAreMadeWhileTheWindowKeepsRunning() {
    ConsoleSetup setup = simSetup();
    auto madeOn = std::make_shared<QThread*>(nullptr);
    setup.makeBackends = [madeOn](const BackendChoice& c) {
      *madeOn = QThread::currentThread();
      QThread::msleep(600);
      return makeBackends(c);
    };
    window_ = std::make_unique<MainWindow>(std::move(setup));
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(startBottle(0)); // an episode on screen, a stage selected: Re-run is on
    QVERIFY(step(Stage::Capture));
    stages()->selectStage(Stage::Capture);
    QVERIFY(find<QAction>("actionRerunFromStage")->isEnabled());
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, [&] { ++ticks; });
    tick.start(10);
    BackendChoice chosen; // the window's are the oracle's: the episode must run with these
    chosen.grounder = "embedded";
    chosen.variant = Variant::NoAffordance;
    QSignalSpy made(window_->settingsReaction(), &SettingsReaction::finished);
    QVERIFY(window_->newEpisodeReaction()->start(QStringLiteral("bottle"), 8, chosen));
    QVERIFY(window_->settingsReaction()->busy());
    stages()->clearSelection(); // a selection does not turn Re-run back on
    stages()->selectStage(Stage::Capture);
    for (const char* action : {"actionNewEpisode", "actionSettings", "actionOpenFolder", "actionStop", "actionPause",
                               "actionRerunFromStage", "actionStep", "actionRun"})
      QVERIFY2(!find<QAction>(action)->isEnabled(), action);
    QVERIFY(!window_->newEpisodeReaction()->start(QStringLiteral("bottle"), 9, chosen)); // one at a time
    QVERIFY2(find<EpisodeStatusBar>("statusBar")->currentMessage().contains("backends"),
             qPrintable(find<EpisodeStatusBar>("statusBar")->currentMessage()));
    QVERIFY(made.wait(kStageTimeoutMs));
    QVERIFY(made.first().first().toBool());
    QVERIFY(*madeOn != nullptr && *madeOn != QThread::currentThread());
    QVERIFY2(ticks >= 5, qPrintable(QString::number(ticks))); // 600 ms of making: the loop ran on
    QVERIFY(QTest::qWaitFor([&] { return !window_->session().busy() && window_->session().hasEpisode(); },
                            kStageTimeoutMs));
    QCOMPARE(window_->session().record().seed, quint64(8));
    QCOMPARE(window_->session().record().backends.at("grounder"), std::string("embedded-geometric"));
    for (const char* action : {"actionNewEpisode", "actionSettings", "actionOpenFolder"})
      QVERIFY2(find<QAction>(action)->isEnabled(), action);
  }

  void modelFilesAreSettingsAndAMissingOneIsLogged() {
    // Every model file field round-trips through the dialog and QSettings.
    BackendChoice choice;
    choice.variant = Variant::Full;
    choice.server.url = "http://gpu-box:8000";
    choice.torchscript.samEncoder = "/models/sam_encoder.pt";
    choice.torchscript.samDecoder = "/models/sam_decoder.pt";
    choice.torchscript.groundingDino = "/models/gdino.pt";
    choice.torchscript.bertVocab = "/models/vocab.txt";
    choice.torchscript.boxThreshold = 0.4;
    choice.torchscript.textThreshold = 0.3;
    choice.affordanceWeights = "/nonexistent/part_affordance.pt";
    SettingsDialog dialog;
    dialog.setValues(choice, {});
    const BackendChoice back = dialog.choice();
    QCOMPARE(back.variant, Variant::Full);
    QCOMPARE(back.server.url, choice.server.url);
    QCOMPARE(back.torchscript.samEncoder, choice.torchscript.samEncoder);
    QCOMPARE(back.torchscript.samDecoder, choice.torchscript.samDecoder);
    QCOMPARE(back.torchscript.groundingDino, choice.torchscript.groundingDino);
    QCOMPARE(back.torchscript.bertVocab, choice.torchscript.bertVocab);
    QCOMPARE(back.torchscript.boxThreshold, 0.4);
    QCOMPARE(back.torchscript.textThreshold, 0.3);
    QCOMPARE(back.affordanceWeights, choice.affordanceWeights);

    // Variant full with weights that are not there: the log names the file, the choice is
    // stored, the backends in use stay.
    const QString inUse = find<EpisodeStatusBar>("statusBar")->backendsText();
    QVERIFY(!applyAndWait(*window_->settingsReaction(), back, dialog.params({})));
    QVERIFY2(logText().contains("Part affordance weights file /nonexistent/part_affordance.pt does not exist"),
             qPrintable(logText()));
    QVERIFY2(logText().contains("/models/sam_decoder.pt does not exist"), qPrintable(logText()));
    QSettings s;
    const BackendChoice stored = backendChoiceFrom(s);
    QCOMPARE(stored.affordanceWeights, choice.affordanceWeights);
    QCOMPARE(stored.torchscript.groundingDino, choice.torchscript.groundingDino);
    QCOMPARE(stored.torchscript.boxThreshold, 0.4);
    QCOMPARE(stored.variant, Variant::Full);
    QCOMPARE(find<EpisodeStatusBar>("statusBar")->backendsText(), inUse);

    // Files that exist are not reported; backends that do not use a missing file still apply.
    QTemporaryDir dir;
    const QString encoder = dir.filePath(QStringLiteral("sam_encoder.pt"));
    QFile f(encoder);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("x");
    f.close();
    BackendChoice other;
    other.torchscript.samEncoder = encoder.toStdString();
    other.torchscript.samDecoder = dir.filePath(QStringLiteral("missing_decoder.pt")).toStdString();
    const QStringList problems = unreadableModelFiles(other);
    QCOMPARE(problems.size(), 1);
    QVERIFY2(problems[0].contains("SAM decoder") && problems[0].contains("missing_decoder.pt"), qPrintable(problems[0]));
    QVERIFY(applyAndWait(*window_->settingsReaction(), other, {}));
    QCOMPARE(QString::fromStdString(backendChoiceFrom(QSettings()).torchscript.samEncoder), encoder);
    QVERIFY(QApplication::activeModalWidget() == nullptr);
  }

  // The annotation workbench's "Use for next episode": the stored choice with those weights,
  // stored and made into the backends new episodes run with.
  void chosenAffordanceWeightsAreStoredAndApplied() {
    QSettings().setValue(settings::kVariant, QStringLiteral("full")); // a variant that scores parts
    QTemporaryDir dir;
    const QString weights = dir.filePath(QStringLiteral("retrained.pt"));
    QVERIFY(QFile::copy(QStringLiteral(":/weights/part_affordance.pt"), weights));
    SettingsReaction* reaction = window_->settingsReaction();
    QSignalSpy done(reaction, &SettingsReaction::finished);
    QVERIFY(reaction->applyAffordanceWeights(weights));
    QVERIFY(done.wait(120000));
    QVERIFY(done.first().first().toBool());
    QCOMPARE(QString::fromStdString(backendChoiceFrom(QSettings()).affordanceWeights), weights);
    QCOMPARE(backendChoiceFrom(QSettings()).variant, Variant::Full);
    // Weights that are not there: stored (the choice stands), the log names them, the
    // backends in use stay.
    done.clear();
    QVERIFY(reaction->applyAffordanceWeights(dir.filePath(QStringLiteral("gone.pt"))));
    QVERIFY(done.wait(120000));
    QVERIFY(!done.first().first().toBool());
    QVERIFY2(logText().contains("gone.pt"), qPrintable(logText()));
  }

  // New episode with backends: the dialog offers the backends Settings does, filled from the stored
  // choice; its OK stores the choice and opens the episode with those backends and that variant.
  void newEpisodeWithBackendsStartsWithTheChosenVariant() {
    QCOMPARE(find<QAction>("actionNewEpisodeWithBackends")->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    NewEpisodeDialog dialog({QStringLiteral("bottle"), QStringLiteral("door")});
    BackendChoice stored;
    stored.grounder = "oracle";
    stored.variant = Variant::NoPrompt;
    dialog.setValues(QStringLiteral("door"), 7, stored);
    QCOMPARE(dialog.task(), QStringLiteral("door"));
    QCOMPARE(dialog.seed(), quint64(7));
    QCOMPARE(dialog.findChild<QComboBox*>("newVariantCombo")->currentText(), QStringLiteral("no-prompt"));
    dialog.findChild<QComboBox*>("newVariantCombo")->setCurrentText(QStringLiteral("no-affordance"));
    const BackendChoice chosen = dialog.choice(stored);
    QCOMPARE(chosen.grounder, std::string("oracle"));
    QCOMPARE(chosen.variant, Variant::NoAffordance);

    QSignalSpy made(window_->settingsReaction(), &SettingsReaction::finished);
    QVERIFY(window_->newEpisodeReaction()->start(QStringLiteral("bottle"), 5, chosen));
    QVERIFY(made.wait(kStageTimeoutMs));
    QVERIFY(QTest::qWaitFor([&] { return !window_->session().busy() && window_->session().hasEpisode(); },
                            kStageTimeoutMs));
    QCOMPARE(window_->session().record().seed, quint64(5));
    QCOMPARE(find<QSpinBox>("seedSpin")->value(), 5);
    const QString backends = find<EpisodeStatusBar>("statusBar")->backendsText();
    QVERIFY2(backends.contains("variant: no-affordance") && backends.contains("oracle"), qPrintable(backends));
    QCOMPARE(backendChoiceFrom(QSettings()).variant, Variant::NoAffordance);

    // A backend that cannot be made starts nothing and says why.
    BackendChoice bad = chosen;
    bad.reasoner = "no-such-reasoner";
    made.clear();
    QVERIFY(window_->newEpisodeReaction()->start(QStringLiteral("bottle"), 6, bad));
    QVERIFY(made.wait(kStageTimeoutMs));
    QCOMPARE(made.first().first().toBool(), false);
    QTest::qWait(50); // a start, had one been queued, would now be under way
    QVERIFY(!window_->session().busy());
    QCOMPARE(window_->session().record().seed, quint64(5));
    QVERIFY2(logText().contains("no-such-reasoner"), qPrintable(logText()));
  }

  void runBenchmarkOpensItsDialogFromTheToolsMenu() {
    QVERIFY(window_->benchmarkRunDialog() == nullptr); // made on first use
    QAction* run = find<QAction>("actionRunBenchmark");
    QCOMPARE(run->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B));
    run->trigger();
    BenchmarkRunDialog* dialog = window_->benchmarkRunDialog();
    QVERIFY(dialog && dialog->isVisible());
    QVERIFY(!dialog->isModal()); // the console stays usable while a benchmark runs
    // It offers the tasks the toolbar offers, every one checked.
    QCOMPARE(int(dialog->request().settings.tasks.size()), window_->findChild<QComboBox*>("taskCombo")->count());
    ShortcutsDialog shortcuts(window_.get());
    QCOMPARE(shortcuts.keysOf(QStringLiteral("Run benchmark…")),
             QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B).toString(QKeySequence::NativeText));
  }

  void revertPutsTheGeneratedCodeBackUndoably() {
    PolicyPanel panel;
    auto* revert = panel.findChild<QPushButton*>("revertCodeButton");
    QVERIFY(revert && !revert->isEnabled()); // nothing generated yet
    EpisodeRecord r;
    r.code.code = "grasp_part()\n";
    r.codeSource = "offline";
    panel.showRecord(r);
    QVERIFY(!revert->isEnabled()); // the editor holds the generated code
    panel.editor()->setPlainText(QStringLiteral("pull_part()\n"));
    QVERIFY(revert->isEnabled());
    revert->click();
    QCOMPARE(panel.editor()->toPlainText(), QStringLiteral("grasp_part()\n"));
    QVERIFY(!revert->isEnabled());
    panel.editor()->undo();
    QCOMPARE(panel.editor()->toPlainText(), QStringLiteral("pull_part()\n"));
    // A re-run with the operator's code keeps the generated code to revert to.
    r.code.code = "pull_part()\n";
    r.codeSource = "operator";
    panel.showRecord(r);
    QCOMPARE(panel.generatedCode(), QStringLiteral("grasp_part()\n"));
    panel.revertToGenerated();
    QCOMPARE(panel.editor()->toPlainText(), QStringLiteral("grasp_part()\n"));
  }

  void theApiKeyIsNeverStored() {
    const QByteArray key = "sk-test-never-on-disk-1234";
    qputenv("OPENAI_API_KEY", key);
    SettingsDialog dialog;
    QVERIFY2(dialog.apiKeyStatus().contains("is set"), qPrintable(dialog.apiKeyStatus()));
    QVERIFY(dialog.findChildren<QLineEdit*>().size() >= 4);
    for (QLineEdit* e : dialog.findChildren<QLineEdit*>()) QVERIFY(!e->text().contains(key));
    BackendChoice choice;
    choice.reasoner = "openai";
    choice.llm.baseUrl = "http://127.0.0.1:9/v1";
    dialog.setValues(choice, {});
    QCOMPARE(dialog.choice().reasoner, std::string("openai"));
    QCOMPARE(dialog.choice().llm.baseUrl, choice.llm.baseUrl);
    QVERIFY(applyAndWait(*window_->settingsReaction(), dialog.choice(), dialog.params({})));
    QSettings s;
    s.sync();
    QFile file(s.fileName());
    QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(s.fileName()));
    const QByteArray stored = file.readAll();
    QVERIFY(stored.contains("openai"));
    QVERIFY(!stored.contains(key));
    qunsetenv("OPENAI_API_KEY");
    QVERIFY(dialog.apiKeyStatus().contains("not set"));
  }

  // A language model's answer shows its model, token counts and latency; a stage whose
  // backend reported none says so rather than showing a number.
  void reasoningPanelShowsTokensAndLatency() {
    EpisodeRecord r;
    r.backends = {{"reasoner", "openai:gpt-4o"}, {"grounder", "oracle"}};
    r.timings = {{Stage::Describe, 900.0}, {Stage::Plan, 1500.0}};
    TextExchange describe{"describe", "openai:gpt-4o", "[system]\nDescribe the part", "The cap.", "gpt-4o-2024-08-06"};
    describe.promptTokens = 1200;
    describe.completionTokens = 30;
    describe.latencyMs = 873;
    TextExchange plan{"plan", "openai:gpt-4o", "[system]\nWrite code", "rotate_part()", ""};
    r.exchanges = {describe, plan};
    auto* panel = find<ReasoningPanel>("reasoningPanel");
    panel->showRecord(r);
    const QString summary = panel->summaryText();
    QVERIFY2(summary.contains("openai:gpt-4o (model gpt-4o-2024-08-06): 1200 prompt + 30 completion tokens, "
                              "answer in 873 ms"),
             qPrintable(summary));
    QVERIFY2(summary.contains("no token counts in the reply, stage 1500.0 ms"), qPrintable(summary));
    const QString sent = find<QPlainTextEdit>("promptSentView")->toPlainText();
    QVERIFY2(sent.contains("Describe the part") && sent.contains("Write code"), qPrintable(sent));
  }
};

QTEST_MAIN(TestConsoleSettings)
#include "test_console_settings.moc"
