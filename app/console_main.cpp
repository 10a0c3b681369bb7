// adarpg-console: the operator console. Argument parsing and wiring only.
#include "AffordanceViewBench.h"
#include "ConsoleIcons.h"
#include "ConsoleSettings.h"
#include "EpisodeSession.h"
#include "EventLoopProbe.h"
#include "LanguageMenu.h"
#include "MainWindow.h"
#include "RecordFolderReaction.h"
#include "SettingsKeys.h"
#include "ObjectFiles.h"
#include "SimScene.h"
#include "TimedApplication.h"
#include "VtkView.h"
#include "WindowScreenshot.h"
#include "common/Error.h"
#include "episode/BackendFactory.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QSettings>
#include <QTimer>
#include <QWindow>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>

namespace {

bool saveScreenshot(QWidget& window, const QString& path) {
  QString error;
  if (adarpg::widgets::saveWindowScreenshot(window, path, &error)) return true;
  std::cerr << "adarpg-console: " << error.toStdString() << "\n";
  return false;
}

// Runs `work` once the window is on screen: after its first expose, and after the window
// system has taken the paint that expose caused (QGuiApplication::sync, a round trip to the X
// server). So what the command line asks for at launch starts on a drawn window, as an
// operator would start it, and the first paint, whose upload the server is still copying
// when the next repaint asks for the image back, is start-up, not a stall of a running episode.
class FirstPaint : public QObject {
public:
  FirstPaint(QWidget& window, std::function<void()> work) : QObject(&window), work_(std::move(work)) {
    if (QWindow* handle = window.windowHandle(); handle && !handle->isExposed()) {
      handle->installEventFilter(this);
      return;
    }
    start();
  }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Expose && static_cast<QWindow*>(watched)->isExposed()) {
      watched->removeEventFilter(this);
      start();
    }
    return false;
  }

private:
  void start() {
    QTimer::singleShot(0, this, [this] {
      QGuiApplication::sync();
      work_();
    });
  }
  std::function<void()> work_;
};

void describeOptions(QCommandLineParser& p) {
  p.setApplicationDescription(QCoreApplication::translate(
      "main", "Operator console for adaptive articulated-object manipulation.\n"
              "Backends come from File > Settings (default: reasoner offline, grounder embedded,\n"
              "variant full)."));
  p.addHelpOption();
  p.addVersionOption();
  p.addOptions({
      {"task", QCoreApplication::translate("main", "Start an episode of this task at launch."), "T"},
      {"seed", QCoreApplication::translate("main", "Seed of that episode (default 0)."), "S"},
      {"object", QCoreApplication::translate("main", "Build this object file (or URDF sidecar) for its task instead of the embedded one."), "FILE"},
      {"run", QCoreApplication::translate("main", "Run the episode to the end at launch.")},
      {"screenshot", QCoreApplication::translate("main", "Once the episode is idle, save the window as a PNG."), "FILE"},
      {"quit", QCoreApplication::translate("main", "Quit after that (exit status 3 if the episode could not run).")},
      {"language", QCoreApplication::translate("main", "User interface language, e.g. en or zh_CN (default: the system's)."), "LANG"},
  });
  // Measurements (docs/benchmarks.md, "Console"); hidden from --help.
  QCommandLineOption bench("bench-affordance-view", "", "POINTS");
  bench.setFlags(QCommandLineOption::HiddenFromHelp);
  QCommandLineOption timing("report-timing");
  timing.setFlags(QCommandLineOption::HiddenFromHelp);
  p.addOption(bench);
  p.addOption(timing);
  p.addPositionalArgument("DIR", QCoreApplication::translate(
                                     "main", "Episode record folder to open (adarpg episode --out DIR, or File > Save)."),
                          "[DIR]");
}

// --help and --version need no window system, so they must not need a display either.
bool onlyAsksForHelp(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QByteArray a(argv[i]);
    if (a == "-h" || a == "--help" || a == "--help-all" || a == "-?" || a == "-v" || a == "--version") return true;
  }
  return false;
}

void nameApplication() {
  QCoreApplication::setOrganizationName(QString::fromLatin1(adarpg::settings::kOrganization));
  QCoreApplication::setApplicationName(QString::fromLatin1(adarpg::settings::kApplication));
  QCoreApplication::setApplicationVersion(QStringLiteral(ADARPG_VERSION)); // CMake's project version
}

} // namespace

int main(int argc, char** argv) {
  QElapsedTimer sinceStart;
  sinceStart.start();
  if (onlyAsksForHelp(argc, argv)) {
    QCoreApplication app(argc, argv);
    nameApplication();
    QCommandLineParser p;
    describeOptions(p);
    p.process(app); // prints and exits
    return 0;
  }
  // Must precede QApplication: GL views (VTK bridge) need a 3.2 core context with depth.
  adarpg::widgets::VtkView::setDefaultSurfaceFormat();
  adarpg::widgets::TimedApplication app(argc, argv);
  app.setWindowIcon(adarpg::widgets::applicationIcon());
  nameApplication();
  QCommandLineParser p;
  describeOptions(p);
  p.process(app);

  // English is the source language; other languages come from the embedded .qm files. The
  // language chosen in the menu last time applies unless --language says otherwise.
  const QString saved = QSettings().value(adarpg::settings::kLanguage).toString();
  const QLocale locale = p.isSet("language") ? QLocale(p.value("language"))
                         : saved.isEmpty()   ? QLocale::system()
                                             : QLocale(saved);
  adarpg::widgets::installLanguage(locale);

  if (p.isSet("bench-affordance-view")) {
    const QJsonObject r = adarpg::widgets::benchAffordanceView(p.value("bench-affordance-view").toInt(), 60);
    std::cout << QJsonDocument(r).toJson(QJsonDocument::Compact).toStdString() << "\n";
    return r.contains("error") ? 2 : 0;
  }

  bool seedOk = true;
  const quint64 seed = p.isSet("seed") ? p.value("seed").toULongLong(&seedOk) : 0;
  if (!seedOk) {
    std::cerr << "adarpg-console: --seed must be a non-negative integer\n";
    return 2;
  }

  adarpg::widgets::ConsoleSetup setup;
  // The window opens with the built-in backends (offline reasoner, embedded grounder, variant
  // full); those of the settings dialog are made once it shows, off the GUI thread (a TorchScript
  // grounder loads for many seconds). Where they cannot be made, the built-in ones stay and the
  // log says so: the settings are kept.
  const QSettings stored;
  try {
    setup.backends = adarpg::makeBackends(adarpg::BackendChoice{});
  } catch (const std::exception& e) {
    std::cerr << "adarpg-console: " << e.what() << "\n";
    return 2;
  }
  setup.config.variant = adarpg::BackendChoice{}.variant;
  setup.config.skills = adarpg::widgets::skillParamsFrom(stored);
  // --object: that file's task is built from it (checked here, so a bad file is named at once).
  adarpg::sim::SceneOptions objectScene;
  std::string objectTask;
  if (p.isSet("object")) {
    objectScene.objectFile = p.value("object").toStdString();
    try {
      objectTask = adarpg::sim::inspectObjectFile(objectScene.objectFile, 0).task;
    } catch (const std::exception& e) {
      std::cerr << "adarpg-console: " << p.value("object").toStdString() << ": " << e.what() << "\n";
      return 2;
    }
  }
  setup.environment = [objectScene, objectTask](const std::string& task, std::uint64_t s) -> std::unique_ptr<adarpg::Environment> {
    if (!objectTask.empty() && task == objectTask) return std::make_unique<adarpg::sim::SimScene>(task, s, objectScene);
    return std::make_unique<adarpg::sim::SimScene>(task, s);
  };
  setup.tasks.clear();
  for (const auto& t : adarpg::sim::simulatedTasks()) setup.tasks << QString::fromStdString(t);
  if (!objectTask.empty() && !setup.tasks.contains(QString::fromStdString(objectTask)))
    setup.tasks << QString::fromStdString(objectTask);

  adarpg::widgets::MainWindow window(std::move(setup));
  window.show();
  // The stored backends: a failure is said on stderr too, and what starts at launch (an episode,
  // a record folder) waits for them.
  auto* settings = window.settingsReaction();
  auto startupErrors = std::make_shared<QMetaObject::Connection>(QObject::connect(
      settings, &adarpg::widgets::SettingsReaction::errorOccurred, &window,
      [](const QString&, const QString& message) { std::cerr << "adarpg-console: " << message.toStdString() << "\n"; }));
  settings->adopt(adarpg::widgets::backendChoiceFrom(stored), adarpg::widgets::skillParamsFrom(stored),
                  [startupErrors](bool) { QObject::disconnect(*startupErrors); });
  // Runs `work` once the session is idle (at once when it already is).
  const auto whenSessionIdle = [&window](std::function<void()> work) {
    auto& session = window.session();
    if (!session.busy()) return work();
    auto conn = std::make_shared<QMetaObject::Connection>();
    *conn = QObject::connect(&session, &adarpg::widgets::EpisodeSession::busyChanged, &window, [conn, work](bool busy) {
      if (busy) return;
      QObject::disconnect(*conn);
      work();
    });
  };
  // Runs `work` once the backends stand and the session has taken them (it is idle again).
  const auto onceBackendsStand = [settings, &window, whenSessionIdle](std::function<void()> work) {
    if (!settings->busy()) return whenSessionIdle(work);
    QObject::connect(settings, &adarpg::widgets::SettingsReaction::finished, &window,
                     [whenSessionIdle, work](bool) { whenSessionIdle(work); }, Qt::SingleShotConnection);
  };
  adarpg::widgets::EventLoopProbe probe(window.session());
  app.setTiming(p.isSet("report-timing"));
  if (p.isSet("report-timing"))
    QTimer::singleShot(0, &window, [&] {
      // The first turn of the event loop after show(): the window is drawn and takes input.
      std::cerr << "{\"startup_ms\": " << sinceStart.nsecsElapsed() / 1e6 << "}\n";
    });

  // --object alone starts an episode of the file's task, as --task would; a --task that names
  // another task is refused rather than quietly building the embedded object.
  if (!objectTask.empty() && p.isSet("task") && p.value("task").toStdString() != objectTask) {
    std::cerr << "adarpg-console: --object builds task '" << objectTask << "'; leave --task out or give that\n";
    return 2;
  }
  const bool scripted = p.isSet("task") || p.isSet("seed") || p.isSet("run");
  if (const QStringList dirs = p.positionalArguments(); !dirs.isEmpty()) {
    if (scripted || dirs.size() > 1) {
      std::cerr << "adarpg-console: give one record folder, or --task/--seed/--run, not both\n";
      return 2;
    }
    // Open the record folder; --screenshot and --quit apply once it is shown (or failed).
    auto* folders = window.recordFolders();
    QObject::connect(folders, &adarpg::widgets::RecordFolderReaction::opened, &window, [&] {
      const bool ok = !p.isSet("screenshot") || saveScreenshot(window, p.value("screenshot"));
      if (p.isSet("quit")) QCoreApplication::exit(ok ? 0 : 1);
    });
    QObject::connect(folders, &adarpg::widgets::RecordFolderReaction::errorOccurred, &window,
                     [&](const QString&, const QString& message) {
                       std::cerr << "adarpg-console: " << message.toStdString() << "\n";
                       if (p.isSet("quit")) QCoreApplication::exit(3);
                     });
    onceBackendsStand([folders, dir = dirs.first()] { folders->openFolder(dir); });
    return app.exec();
  }
  const bool report = p.isSet("screenshot") || p.isSet("quit");
  const bool startAtLaunch = scripted || !objectTask.empty();
  const QString task = p.isSet("task")        ? p.value("task")
                       : !objectTask.empty() ? QString::fromStdString(objectTask)
                                             : QStringLiteral("bottle");
  // Once the scripted episode's requests have finished: judge the outcome, save and maybe quit.
  const auto reportOutcome = [&] {
    const auto& session = window.session();
    const bool ran = session.hasEpisode() && !session.record().infrastructureFailure &&
                     (!p.isSet("run") || session.record().verdict.has_value());
    bool ok = ran;
    if (p.isSet("screenshot")) ok = saveScreenshot(window, p.value("screenshot")) && ok;
    if (p.isSet("report-timing")) {
      QJsonObject r = probe.report();
      r.insert("slowest_events", app.slowestEvents());
      std::cerr << QJsonDocument(r).toJson(QJsonDocument::Compact).toStdString() << "\n";
    }
    if (p.isSet("quit")) QCoreApplication::exit(ran ? (ok ? 0 : 1) : 3);
  };
  if (startAtLaunch || report) {
    new FirstPaint(window, [&] {
      if (p.isSet("report-timing"))
        std::cerr << "{\"window_painted_ms\": " << sinceStart.nsecsElapsed() / 1e6 << "}\n";
      onceBackendsStand([&] {
        if (!startAtLaunch) {
          // Nothing to run: report on the window as it opened.
          if (p.isSet("screenshot") && !saveScreenshot(window, p.value("screenshot")) && p.isSet("quit"))
            QCoreApplication::exit(1);
          else if (p.isSet("quit"))
            QCoreApplication::exit(0);
          return;
        }
        window.startEpisode(task, seed);
        if (p.isSet("run")) window.session().runToEnd();
        whenSessionIdle(reportOutcome); // once: later steps by the operator are not scripted
      });
    });
  }
  return app.exec();
}
