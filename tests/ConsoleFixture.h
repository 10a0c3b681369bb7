#pragma once
/// The console window that the widget-tier console suites drive, offscreen, with oracle grounding
/// and uniform scores, and the operator's steps on it (start an episode, step, apply code).
#include "core/episode/BackendFactory.h"
#include "sim/SimScene.h"
#include "sim/objects/ModelLinks.h"
#include "widgets/panels/PolicyEditor.h"
#include "widgets/panels/StageListPanel.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/window/MainWindow.h"

#include <QAction>
#include <QCoreApplication>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTest>

#include <memory>

namespace adarpg::testfix {

using namespace adarpg::widgets;

constexpr int kStageTimeoutMs = 120000; // a stage may take tens of seconds on a loaded CPU

inline ConsoleSetup simSetup() {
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
  s.modelLinks = sim::modelLinkSource(); // as the console's: Open object/URDF… samples with the simulator's code
  return s;
}

class ConsoleFixture {
protected:
  std::unique_ptr<MainWindow> window_;

  template <class T>
  T* find(const char* name) {
    T* w = window_->findChild<T*>(QString::fromLatin1(name));
    if (!w) qFatal("no child %s", name);
    return w;
  }
  QString logText() { return find<QPlainTextEdit>("logView")->toPlainText(); }
  StageListPanel* stages() { return find<StageListPanel>("stageList"); }

  // Starts a bottle episode through the toolbar and waits until it is open.
  bool startBottle(quint64 seed) {
    find<QSpinBox>("seedSpin")->setValue(static_cast<int>(seed));
    QAction* newEpisode = find<QAction>("actionNewEpisode");
    if (!newEpisode->isEnabled()) return false;
    newEpisode->trigger();
    return QTest::qWaitFor([&] { return !window_->session().busy() && window_->session().hasEpisode(); },
                           kStageTimeoutMs);
  }
  // Steps from capture through plan, each stage in turn.
  bool stepThroughPlan() {
    for (Stage s :
         {Stage::Capture, Stage::Describe, Stage::Ground, Stage::Segment, Stage::Lift, Stage::Afford, Stage::Plan})
      if (!step(s)) return false;
    return true;
  }
  // Puts `code` in the policy editor, applies it and waits until the session is idle again.
  bool applyCode(const QString& code) {
    find<PolicyEditor>("policyEditor")->setPlainText(code);
    QTest::mouseClick(find<QPushButton>("applyCodeButton"), Qt::LeftButton);
    return QTest::qWaitFor([&] { return !window_->session().busy(); }, kStageTimeoutMs);
  }
  // Presses Step (or its shortcut) and waits for that stage to finish.
  bool step(Stage expected, bool byKey = false) {
    if (window_->session().next() != expected) return false;
    QAction* stepAction = find<QAction>("actionStep");
    if (!stepAction->isEnabled()) return false;
    if (byKey) {
      QWidget* stageList = stages();
      stageList->setFocus();
      QTest::keyClick(stageList, Qt::Key_Space);
      if (!window_->session().busy() && window_->session().next() == expected) return false; // not taken
    } else {
      stepAction->trigger();
    }
    // At the execute stage every step runs one skill call: step until the policy has finished.
    for (;;) {
      if (!QTest::qWaitFor([&] { return !window_->session().busy() || window_->session().waitingCall(); },
                           kStageTimeoutMs))
        return false;
      if (!window_->session().waitingCall()) return true;
      if (!stepAction->isEnabled()) return false;
      stepAction->trigger();
    }
  }

  /// QSettings go to a test location of their own for each suite, so suites run side by side.
  static void initSuite(const char* name) {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("AdaRPG-test"));
    QCoreApplication::setApplicationName(QString::fromLatin1(name));
  }
  /// Each test starts from the default layout and a new window.
  void openWindow() {
    QSettings().clear();
    window_ = std::make_unique<MainWindow>(simSetup());
    window_->show();
  }
};

} // namespace adarpg::testfix
