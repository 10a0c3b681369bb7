// Tier 3 (label "gl"): the console's main window with live OpenGL views under an X server
// (Xvfb + llvmpipe in scripts/test.sh). Checks pictures of the whole window, as
// `adarpg-console --screenshot` saves them, rather than widget state. Skipped without $DISPLAY.
#include "widgets/views/AffordanceView.h"
#include "widgets/views/CameraView.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/window/MainWindow.h"
#include "widgets/panels/PolicyEditor.h"
#include "tests/ApplySettings.h"
#include "tests/GlTestMain.h"
#include "widgets/reactions/SettingsReaction.h"
#include "sim/SimScene.h"
#include "widgets/panels/SkillCallsPanel.h"
#include "widgets/panels/StageListPanel.h"
#include "widgets/views/VtkView.h"
#include "widgets/window/WindowScreenshot.h"
#include "core/episode/BackendFactory.h"

#include <QAction>
#include <QApplication>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

constexpr int kStageTimeoutMs = 180000; // llvmpipe and the simulator share 2 cores

ConsoleSetup simSetup() {
  ConsoleSetup s;
  // Oracle grounding and uniform scores: link names as box phrases and one heatmap colour,
  // which the checks below read; the console's own defaults are the embedded backends.
  BackendChoice choice;
  choice.grounder = "oracle";
  choice.variant = Variant::NoAffordance;
  s.backends = makeBackends(choice);
  s.config.variant = choice.variant;
  s.environment = [](const std::string& task, std::uint64_t seed) -> std::unique_ptr<Environment> {
    return std::make_unique<sim::SimScene>(task, seed);
  };
  return s;
}

bool near(QRgb a, const QColor& b, int tolerance) {
  return std::abs(qRed(a) - b.red()) <= tolerance && std::abs(qGreen(a) - b.green()) <= tolerance &&
         std::abs(qBlue(a) - b.blue()) <= tolerance;
}

/// Pixels of `shot` inside `area` within `tolerance` of `colour` on every channel.
int countNear(const QImage& shot, const QRect& area, const QColor& colour, int tolerance) {
  int n = 0;
  const QRect a = area.intersected(shot.rect());
  for (int y = a.top(); y <= a.bottom(); ++y)
    for (int x = a.left(); x <= a.right(); ++x) n += near(shot.pixel(x, y), colour, tolerance);
  return n;
}

struct OverlayCheck {
  int sampled = 0;
  int tinted = 0;     ///< pixels that match the camera image blended with the mask colour
  int discerning = 0; ///< pixels where the plain image would not have matched
};

/// Compares the screenshot, at the interior pixels of the mask, with the camera image blended
/// with the mask colour: the overlay really is drawn where the mask is.
OverlayCheck checkOverlay(const QImage& shot, const CameraView& camera, const QPoint& offset, const EpisodeRecord& r) {
  OverlayCheck c;
  const QRectF target = camera.imageRect();
  const Frame& f = r.frame;
  const Mask& m = r.mask;
  if (target.isEmpty() || m.width != f.width || m.height != f.height) return c;
  const QColor tint = CameraView::maskColour();
  const double alpha = tint.alphaF();
  const double sx = f.width / target.width(), sy = f.height / target.height();
  auto masked = [&](int u, int v) {
    return u >= 0 && v >= 0 && u < m.width && v < m.height && m.data[std::size_t(v) * m.width + u] != 0;
  };
  for (int y = int(target.top()); y < int(target.bottom()); ++y)
    for (int x = int(target.left()); x < int(target.right()); ++x) {
      const int u = int((x + 0.5 - target.left()) * sx), v = int((y + 0.5 - target.top()) * sy);
      // Interior only: smooth scaling blends the mask's edge with its surroundings, and the
      // grounded box is drawn along it.
      bool interior = true;
      for (int dv = -3; dv <= 3 && interior; ++dv)
        for (int du = -3; du <= 3 && interior; ++du) interior = masked(u + du, v + dv);
      if (!interior) continue;
      const std::uint8_t* px = f.rgb.data() + 3 * (std::size_t(v) * f.width + u);
      const QColor plain(px[0], px[1], px[2]);
      const QColor expected(int(std::lround(alpha * tint.red() + (1 - alpha) * px[0])),
                            int(std::lround(alpha * tint.green() + (1 - alpha) * px[1])),
                            int(std::lround(alpha * tint.blue() + (1 - alpha) * px[2])));
      const QRgb seen = shot.pixel(QPoint(x, y) + offset);
      ++c.sampled;
      c.tinted += near(seen, expected, 16);
      c.discerning += !near(seen, plain, 16);
    }
  return c;
}

} // namespace

class TestConsoleGl : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;

  template <class T>
  T* find(const char* name) {
    T* w = window_->findChild<T*>(QString::fromLatin1(name));
    if (!w) qFatal("no child %s", name);
    return w;
  }
  bool idle() {
    return QTest::qWaitFor([&] { return !window_->session().busy(); }, kStageTimeoutMs);
  }
  /// Heatmap pixels of `score` in the affordance view's cloud area of a window screenshot.
  int heatPixels(const QImage& shot, double score) {
    AffordanceView* view = window_->affordanceView();
    const QRect area = view->cloudArea().translated(view->mapTo(window_.get(), QPoint(0, 0)));
    return countNear(shot, area, view->heatColour(score), 30);
  }
  QStringList skillCalls() {
    auto* calls = find<SkillCallsPanel>("skillCallList");
    QStringList out;
    for (int i = 0; i < calls->topLevelItemCount(); ++i)
      out << calls->topLevelItem(i)->text(SkillCallsPanel::SkillColumn) + "(" +
                 calls->topLevelItem(i)->text(SkillCallsPanel::ArgsColumn) + ")";
    return out;
  }

private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("AdaRPG-test"));
    QCoreApplication::setApplicationName(QStringLiteral("test_console_gl"));
  }
  void init() {
    QSettings().clear(); // the default layout, every dock visible
    window_ = std::make_unique<MainWindow>(simSetup());
    window_->resize(1440, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    // Shortcuts reach only the active window.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    const auto views = window_->findChildren<VtkView*>();
    QCOMPARE(views.size(), 2);
    for (VtkView* v : views) QVERIFY2(v->hasGl(), qPrintable(v->placeholderText()));
  }
  void cleanup() { window_.reset(); }

  // The screenshot after a full bottle episode shows the mask overlay in the camera view and
  // the heatmap in the affordance view; editing the code and re-running changes the calls.
  void fullEpisodeScreenshotAndCodeRerun() {
    window_->startEpisode(QStringLiteral("bottle"), 3);
    QVERIFY(idle());
    QSignalSpy finished(&window_->session(), &EpisodeSession::episodeFinished);
    find<QAction>("actionRun")->trigger();
    QVERIFY(idle());
    QCOMPARE(finished.count(), 1);
    const EpisodeRecord rec = window_->session().record();
    QVERIFY(rec.verdict.has_value());
    QVERIFY(rec.mask.count() > 0);
    QVERIFY(!rec.scores.empty());

    const QImage shot = grabWindow(*window_);
    QCOMPARE(shot.size(), window_->size() * window_->devicePixelRatio());
    auto* camera = find<CameraView>("cameraView");
    const OverlayCheck overlay = checkOverlay(shot, *camera, camera->mapTo(window_.get(), QPoint(0, 0)), rec);
    QVERIFY2(overlay.sampled > 50, qPrintable(QString::number(overlay.sampled)));
    QVERIFY2(overlay.tinted > 0.9 * overlay.sampled && overlay.discerning > 0.9 * overlay.sampled,
             qPrintable(QStringLiteral("%1 of %2 tinted, %3 unlike the plain image")
                            .arg(overlay.tinted)
                            .arg(overlay.sampled)
                            .arg(overlay.discerning)));
    // The stand-in affordance stage scores uniformly: every part point has the same colour.
    const std::set<float> scores(rec.scores.begin(), rec.scores.end());
    for (float s : scores) {
      const int n = heatPixels(shot, s);
      QVERIFY2(n > 30, qPrintable(QStringLiteral("%1 pixels of score %2").arg(n).arg(s)));
    }

    const QStringList before = skillCalls();
    QVERIFY(!before.isEmpty());
    auto* editor = find<PolicyEditor>("policyEditor");
    editor->setPlainText(QStringLiteral("log('edited')\nrotate_part(clockwise=False)\nrotate_part(clockwise=False)\n"));
    auto* apply = find<QPushButton>("applyCodeButton");
    QVERIFY(apply->isEnabled()); // a finished episode takes the edit by re-running
    QTest::mouseClick(apply, Qt::LeftButton);
    QVERIFY(idle());
    QCOMPARE(finished.count(), 2);
    const QStringList after = skillCalls();
    QCOMPARE(after, QStringList({"rotate_part(clockwise=False)", "rotate_part(clockwise=False)"}));
    QVERIFY(after != before);
    const EpisodeRecord again = window_->session().record();
    QCOMPARE(again.codeSource, std::string("operator"));
    QCOMPARE(again.inputs.at("segment"), std::string("recorded"));
  }

  // Space (or F10) steps every stage, and every skill call of the execute stage, drawn as it goes:
  // grey part cloud after lift, heatmap after afford, the waiting call's line marked.
  void keyboardStepsToJudge() {
    window_->startEpisode(QStringLiteral("bottle"), 2);
    QVERIFY(idle());
    auto* stages = find<StageListPanel>("stageList");
    auto* editor = find<PolicyEditor>("policyEditor");
    int steps = 0, callSteps = 0;
    while (window_->session().next() != Stage::Done && steps < 80) {
      const Stage s = window_->session().next();
      const bool atCall = window_->session().waitingCall().has_value();
      stages->setFocus();
      // Space and F10 both step (a debugger's Step Over); alternate them.
      QTest::keyClick(stages, steps % 2 ? Qt::Key_F10 : Qt::Key_Space);
      QVERIFY2(window_->session().busy() || window_->session().next() != s, toString(s)); // the key was taken
      QVERIFY(QTest::qWaitFor([&] { return !window_->session().busy() || window_->session().waitingCall(); },
                              kStageTimeoutMs));
      if (const auto& w = window_->session().waitingCall()) {
        QCOMPARE(editor->executingLine(), w->line);
        QVERIFY2(editor->document()->findBlockByNumber(w->line - 1).text().contains(w->skill), qPrintable(w->skill));
      }
      ++steps;
      if (atCall) {
        ++callSteps;
        continue;
      }
      if (s == Stage::Lift) {
        QCOMPARE(heatPixels(grabWindow(*window_), 1.0), 0); // lifted, not scored: no heatmap yet
      } else if (s == Stage::Afford) {
        QVERIFY(heatPixels(grabWindow(*window_), 1.0) > 30);
      }
    }
    // One key per stage and one more per skill call (the first key of execute starts the policy).
    QCOMPARE(callSteps, static_cast<int>(window_->session().record().skillEvents.size()));
    QVERIFY(callSteps > 0);
    QCOMPARE(steps, static_cast<int>(allStages().size()) + callSteps);
    QCOMPARE(stages->statusOf(Stage::Judge), QStringLiteral("done"));
    QVERIFY(window_->session().record().verdict.has_value());
  }

  // With the console's defaults (embedded grounding, the trained part model) the bottle cap's
  // cloud shows the model's scores: its low and its high scores in their own colours.
  void partModelHeatmapAfterAFullEpisode() {
    BackendChoice defaults; // embedded grounder, variant full, the embedded weights
    QVERIFY(applyAndWait(*window_->settingsReaction(), defaults, window_->session().config().skills));
    window_->startEpisode(QStringLiteral("bottle"), 3);
    QVERIFY(idle());
    find<QAction>("actionRun")->trigger();
    QVERIFY(idle());
    const EpisodeRecord rec = window_->session().record();
    QVERIFY(rec.verdict.has_value());
    QCOMPARE(rec.variant, Variant::Full);
    std::vector<float> sorted = rec.scores;
    QVERIFY(sorted.size() > 100);
    std::sort(sorted.begin(), sorted.end());
    const float low = sorted[sorted.size() / 10], high = sorted[sorted.size() * 9 / 10];
    QVERIFY2(high - low > 0.5f, qPrintable(QStringLiteral("scores %1 to %2").arg(low).arg(high)));
    window_->affordanceView()->view()->renderNow();
    const QImage shot = grabWindow(*window_);
    for (float s : {low, high}) {
      const int n = heatPixels(shot, s);
      QVERIFY2(n > 20, qPrintable(QStringLiteral("%1 pixels of score %2").arg(n).arg(s)));
    }
  }

  // The documented automation line: the console runs an episode at launch, saves a picture of
  // the whole window and exits 0 (its settings in a fresh folder, so a user's cannot leak in).
  void commandLineRunSavesAScreenshot() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    QProcess console;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    console.setProcessEnvironment(env);
    console.start(QCoreApplication::applicationDirPath() + QStringLiteral("/adarpg-console"),
                  {QStringLiteral("--task"), QStringLiteral("bottle"), QStringLiteral("--seed"), QStringLiteral("3"),
                   QStringLiteral("--run"), QStringLiteral("--screenshot"), png, QStringLiteral("--quit")});
    QVERIFY2(console.waitForFinished(kStageTimeoutMs), "the console did not exit");
    QCOMPARE(console.exitStatus(), QProcess::NormalExit);
    QVERIFY2(console.exitCode() == 0, console.readAllStandardError().constData());
    const QImage shot(png);
    QVERIFY2(!shot.isNull(), qPrintable(png));
    QVERIFY2(shot.width() >= 800 && shot.height() >= 600,
             qPrintable(QStringLiteral("%1x%2").arg(shot.width()).arg(shot.height())));
    // A drawn window, not a blank image: many distinct colours.
    std::set<QRgb> colours;
    for (int y = 0; y < shot.height(); y += 7)
      for (int x = 0; x < shot.width(); x += 7) colours.insert(shot.pixel(x, y));
    QVERIFY2(colours.size() > 200, qPrintable(QString::number(colours.size())));
  }

  // Scores across the range come out in the colour bar's colours (synthetic cloud: the
  // episode's stand-in affordance stage scores uniformly).
  void heatmapSpansTheColourRange() {
    PartCloud cloud;
    std::vector<float> scores;
    for (int i = 0; i < 5; ++i)
      for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
          // Stacked along y: framed in the middle of the view, clear of the colour bar.
          cloud.points.emplace_back(0.5f + 0.001f * x, 0.05f * i + 0.001f * y, 0.2f);
          cloud.normals.emplace_back(0.f, 0.f, 1.f);
          scores.push_back(0.25f * i);
        }
    window_->affordanceView()->showPart(cloud, scores, std::nullopt);
    window_->affordanceView()->view()->renderNow();
    const QImage shot = grabWindow(*window_);
    if (qEnvironmentVariableIsSet("ADARPG_TEST_SHOTS"))
      shot.save(qEnvironmentVariable("ADARPG_TEST_SHOTS") + "/heatmap.png");
    for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const int n = heatPixels(shot, s);
      QVERIFY2(n > 20, qPrintable(QStringLiteral("%1 pixels of score %2").arg(n).arg(s)));
    }
  }
};

int main(int argc, char** argv) { return test::glTestMain<TestConsoleGl>(argc, argv); }

#include "test_console_gl.moc"
