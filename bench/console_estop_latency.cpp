// The console's emergency stop on a robot behind the bridge, measured: an `adarpg robot-server`
// child (bottle, seed 0) on loopback, an offscreen console window whose robot URL names it, an
// episode run to its first motion and confirmed; once the server has said for 50 ms that the
// arm moves, the Esc key. "At rest" is the stopped motion's reply reaching the episode's bridge
// client: the server sends it when the motion has returned, and the simulated arm returns from a
// stopped motion once it has settled (joint speeds below 0.01 rad/s, at most 0.6 s of simulated
// time; sim/arm/SimArm.cpp). Beside it: Esc to the stop's acknowledgement on the control
// channel; Esc to the first heartbeat reply (sent after the key, on a thread of its own, back to
// back) that says the arm is stopped and no longer moving, a cross-check from the server's side;
// and Esc to the stopped skill call's return in the console.
//   usage: adarpg-console-estop-latency ADARPG [runs]
#include "sim/SimScene.h"
#include "core/episode/BackendFactory.h"
#include "core/robot/RobotBridgeEnvironment.h"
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
#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iterator>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

using namespace adarpg;
using namespace adarpg::widgets;
using Clock = std::chrono::steady_clock;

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

double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/// Heartbeats on the control channel, back to back on one socket, each reply kept with the
/// times it was sent and answered.
class ControlWatch {
public:
  struct Sample {
    Clock::time_point sent, answered;
    bool moving = false, stopped = false;
  };

  explicit ControlWatch(const std::string& control) : thread_([this, control] { run(control); }) {}
  ~ControlWatch() {
    quit_ = true;
    thread_.join();
  }
  /// True when the latest replies have said the arm moves for at least `ms` without a break.
  bool movingFor(double ms) const {
    std::lock_guard<std::mutex> l(m_);
    if (samples_.empty() || !samples_.back().moving) return false;
    auto first = samples_.rbegin();
    while (std::next(first) != samples_.rend() && std::next(first)->moving) ++first;
    return msBetween(first->answered, samples_.back().answered) >= ms;
  }
  std::optional<Sample> last() const {
    std::lock_guard<std::mutex> l(m_);
    if (samples_.empty()) return std::nullopt;
    return samples_.back();
  }
  /// The first reply to a heartbeat sent at or after `t` that says the arm is stopped and still.
  std::optional<Sample> atRestAfter(Clock::time_point t) const {
    std::lock_guard<std::mutex> l(m_);
    for (const Sample& s : samples_)
      if (s.sent >= t && s.stopped && !s.moving) return s;
    return std::nullopt;
  }

private:
  void run(const std::string& control) {
    zmq::context_t ctx{1};
    zmq::socket_t s(ctx, zmq::socket_type::req);
    s.set(zmq::sockopt::linger, 0);
    s.set(zmq::sockopt::rcvtimeo, 5000);
    s.connect(control);
    const std::string beat = nlohmann::json({{"op", "heartbeat"}, {"v", 1}}).dump();
    while (!quit_) {
      Sample x;
      x.sent = Clock::now();
      zmq::message_t reply;
      if (!s.send(zmq::buffer(beat), zmq::send_flags::none) || !s.recv(reply)) return;
      x.answered = Clock::now();
      const auto j = nlohmann::json::parse(reply.to_string(), nullptr, false);
      x.moving = j.is_object() && j.value("moving", false);
      x.stopped = j.is_object() && j.value("stopped", false);
      std::lock_guard<std::mutex> l(m_);
      samples_.push_back(x);
    }
  }

  mutable std::mutex m_;
  std::vector<Sample> samples_;
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

void printSummary(const char* what, std::vector<double> v) {
  if (v.empty()) return;
  std::sort(v.begin(), v.end());
  const double median = v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
  std::printf("%s: median %.1f ms, min %.1f ms, max %.1f ms (%zu runs)\n", what, median, v.front(), v.back(), v.size());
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
  std::vector<double> replyMs, restMs, ackMs, returnMs, pollMs;
  int failed = 0;
  for (int run = 0; run < runs; ++run) {
    QProcess server;
    server.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    server.start(QString::fromLocal8Bit(argv[1]),
                 {"robot-server", "--task", "bottle", "--seed", "0", "--bind", "tcp://127.0.0.1:0", "--json"});
    server.waitForStarted(10000);
    while (!server.canReadLine() && server.state() == QProcess::Running) server.waitForReadyRead(60000);
    const QJsonObject endpoints = QJsonDocument::fromJson(server.readLine()).object();
    const QString endpoint = endpoints.value("endpoint").toString();
    const std::string control = endpoints.value("control").toString().toStdString();
    QSettings().clear();
    QSettings().setValue(settings::kRobotUrl, endpoint);
    ConsoleSetup setup;
    BackendChoice choice;
    choice.grounder = "oracle";
    choice.variant = Variant::NoAffordance;
    setup.backends = makeBackends(choice);
    setup.config.variant = choice.variant;
    // The episode's own bridge client, kept in sight: its safety events show when the stopped
    // motion's reply came (the worker thread makes and owns it; it lives until the window goes).
    std::atomic<RobotBridgeEnvironment*> bridge{nullptr};
    setup.environment = [&bridge, url = endpoint.toStdString()](const std::string&,
                                                                std::uint64_t) -> std::unique_ptr<Environment> {
      auto env = std::make_unique<RobotBridgeEnvironment>(url);
      bridge = env.get();
      return env;
    };
    MainWindow window(setup);
    window.show();
    EpisodeSession& session = window.session();
    window.startEpisode(QStringLiteral("bottle"), 0);
    bool ok = waitUntil([&] { return session.hasEpisode() && !session.busy(); }, 300000) &&
              waitUntil([&] { return window.robot()->link().state() == RobotLink::State::Connected; }, 60000);
    session.runToEnd();
    ok = ok && waitUntil([&] { return session.motionNeedsConfirmation(); }, 300000);
    Clock::time_point esc;
    std::optional<Clock::time_point> returned;
    QString note;
    QObject::connect(&session, &EpisodeSession::skillEvent, &window, [&](const SkillEvent& e) {
      // The first call to come back after the key that says it was stopped (a call that came
      // back just before the key may be delivered after it).
      if (esc != Clock::time_point() && !returned && e.note.find("stop") != std::string::npos) {
        returned = Clock::now();
        note = QString::fromStdString(e.note);
      }
    });
    std::optional<ControlWatch::Sample> rest;
    std::optional<Clock::time_point> replied;
    // The reply of the motion the stop ended, or of the motion refused after a stop between motions.
    auto stoppedReply = [&] {
      if (!bridge) return false;
      for (const std::string& e : bridge.load()->safetyEvents())
        if (e.find(": stopped: emergency stop") != std::string::npos ||
            e.find(": refused: the arm is stopped") != std::string::npos)
          return true;
      return false;
    };
    bool movingAtEsc = false;
    {
      ControlWatch watch(control);
      window.robot()->confirmMotionAction()->trigger();
      // A motion under way for a while (the first long one), so that the stop meets a moving arm.
      ok = ok && waitUntil([&] { return watch.movingFor(50); }, 300000);
      const auto before = watch.last();
      movingAtEsc = before && before->moving;
      esc = Clock::now();
      QTest::keyClick(&window, Qt::Key_Escape);
      ok = ok && waitUntil(
                     [&] {
                       if (!replied && stoppedReply()) replied = Clock::now();
                       return replied && watch.atRestAfter(esc).has_value();
                     },
                     60000);
      rest = watch.atRestAfter(esc);
    }
    ok = ok && waitUntil([&] { return !session.busy(); }, 300000);
    const double ack = window.robot()->lastStopAckMs();
    if (ok && rest && replied && movingAtEsc) {
      replyMs.push_back(msBetween(esc, *replied));
      restMs.push_back(msBetween(esc, rest->answered));
      pollMs.push_back(msBetween(rest->sent, rest->answered));
      ackMs.push_back(ack);
      if (returned) returnMs.push_back(msBetween(esc, *returned));
    } else {
      ++failed;
    }
    std::printf("run %d: %s Esc -> stop acknowledged %.1f ms, Esc -> arm at rest (the stopped motion's reply) %.1f ms, "
                "Esc -> a heartbeat says stopped and still %.1f ms (its round trip %.2f ms), Esc -> stopped skill "
                "call returned %.1f ms  [%s]%s\n",
                run, movingAtEsc ? "arm moving at Esc;" : "arm NOT moving at Esc;", ack,
                replied ? msBetween(esc, *replied) : -1.0, rest ? msBetween(esc, rest->answered) : -1.0,
                rest ? msBetween(rest->sent, rest->answered) : -1.0, returned ? msBetween(esc, *returned) : -1.0,
                qPrintable(note), ok ? "" : "  (a wait timed out)");
    std::fflush(stdout);
    server.terminate();
    server.waitForFinished(10000);
  }
  printSummary("Esc -> arm at rest (the stopped motion's reply at the client)", replyMs);
  printSummary("Esc -> a heartbeat says stopped and still", restMs);
  printSummary("Esc -> stop acknowledged", ackMs);
  printSummary("Esc -> stopped skill call returned", returnMs);
  printSummary("round trip of the heartbeat that saw the arm at rest", pollMs);
  if (failed) std::printf("%d run(s) left out: a wait timed out or the arm was not moving at Esc\n", failed);
  return failed ? 1 : 0;
}
