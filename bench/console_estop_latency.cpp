// The console's emergency stop on a robot behind the bridge, measured: an `adarpg robot-server`
// child (bottle, seed 0) on loopback, an offscreen console window whose robot URL names it, an
// episode run to its first motion; then the Esc key, and the time until the stopped motion's
// skill call comes back (the server replies once the arm has settled: at rest), and until the
// control channel acknowledged the stop.  usage: adarpg-console-estop-latency ADARPG [runs]
#include "sim/SimScene.h"
#include "core/episode/BackendFactory.h"
#include "widgets/reactions/RobotReaction.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/session/RobotEnvironment.h"
#include "widgets/session/RobotLink.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/window/MainWindow.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

#include <cstdio>
#include <cstdlib>
#include <functional>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return true;
}

} // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s ADARPG [runs]\n", argv[0]);
    return 2;
  }
  const int runs = argc > 2 ? std::atoi(argv[2]) : 3;
  QStandardPaths::setTestModeEnabled(true); // a settings file of its own, not the operator's
  QCoreApplication::setOrganizationName(QStringLiteral("AdaRPG-measure"));
  QCoreApplication::setApplicationName(QStringLiteral("console-estop-latency"));
  for (int run = 0; run < runs; ++run) {
    QProcess server;
    server.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    server.start(QString::fromLocal8Bit(argv[1]),
                 {"robot-server", "--task", "bottle", "--seed", "0", "--bind", "tcp://127.0.0.1:0", "--json"});
    server.waitForStarted(10000);
    while (!server.canReadLine() && server.state() == QProcess::Running) server.waitForReadyRead(60000);
    const QString endpoint = QJsonDocument::fromJson(server.readLine()).object().value("endpoint").toString();
    QSettings().clear();
    QSettings().setValue(settings::kRobotUrl, endpoint);
    ConsoleSetup setup;
    BackendChoice choice;
    choice.grounder = "oracle";
    choice.variant = Variant::NoAffordance;
    setup.backends = makeBackends(choice);
    setup.config.variant = choice.variant;
    setup.environment = robotOrSimulator({});
    MainWindow window(setup);
    window.show();
    EpisodeSession& session = window.session();
    window.startEpisode(QStringLiteral("bottle"), 0);
    bool ok = waitUntil([&] { return session.hasEpisode() && !session.busy(); }, 300000) &&
              waitUntil([&] { return window.robot()->link().state() == RobotLink::State::Connected; }, 60000);
    session.runToEnd();
    ok = ok && waitUntil([&] { return session.motionNeedsConfirmation(); }, 300000);
    QElapsedTimer sinceEsc;
    double atRestMs = -1;
    QString note;
    int calls = 0;
    QObject::connect(&session, &EpisodeSession::skillEvent, &window, [&](const SkillEvent& e) {
      ++calls;
      if (sinceEsc.isValid() && atRestMs < 0) {
        atRestMs = sinceEsc.nsecsElapsed() / 1e6;
        note = QString::fromStdString(e.note);
      }
    });
    window.robot()->confirmMotionAction()->trigger();
    // The first call moves the arm; the next one is under way right after it returns.
    ok = ok && waitUntil([&] { return calls >= 1; }, 300000);
    sinceEsc.start();
    QTest::keyClick(&window, Qt::Key_Escape);
    const double ackMs = window.robot()->lastStopAckMs();
    ok = ok && waitUntil([&] { return !session.busy(); }, 300000);
    std::printf(
        "run %d: Esc -> stop acknowledged %.1f ms, Esc -> stopped call returned (arm at rest) %.1f ms  [%s]%s\n", run,
        ackMs, atRestMs, qPrintable(note), ok ? "" : "  (a wait timed out)");
    server.terminate();
    server.waitForFinished(10000);
  }
  return 0;
}
