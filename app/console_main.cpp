// adarpg-console: the operator console. Argument parsing and wiring only; what the command
// line asks for at launch is ConsoleLaunch's.
#include "app/ConsoleLaunch.h"
#include "sim/arm/ArmSelfMask.h"
#include "sim/ObjectFiles.h"
#include "sim/SimScene.h"
#include "sim/objects/ModelLinks.h"
#include "core/episode/BackendFactory.h"
#include "widgets/measure/AffordanceViewBench.h"
#include "widgets/measure/TimedApplication.h"
#include "widgets/session/ConsoleSettings.h"
#include "widgets/session/RobotEnvironment.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/views/VtkView.h"
#include "widgets/window/ConsoleIcons.h"
#include "widgets/window/LanguageMenu.h"
#include "widgets/window/MainWindow.h"
#include "widgets/window/Workspaces.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QSettings>

#include <iostream>
#include <memory>
#include <optional>

namespace {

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
      {"object",
       QCoreApplication::translate(
           "main", "Build this object file (or URDF sidecar) for its task instead of the embedded one."),
       "FILE"},
      {"run", QCoreApplication::translate("main", "Run the episode to the end at launch.")},
      {"screenshot", QCoreApplication::translate("main", "Once the episode is idle, save the window as a PNG."), "FILE"},
      {"quit", QCoreApplication::translate("main", "Quit after that (exit status 3 if the episode could not run).")},
      {"workspace",
       QCoreApplication::translate("main", "Open this workspace: episode (the episode's views) or annotate (the "
                                           "annotation workbench; an episode run or a record folder opened at launch "
                                           "then opens its part cloud there). Default: the one shown last."),
       "NAME"},
      {"language",
       QCoreApplication::translate("main", "User interface language, e.g. en or zh_CN (default: the system's)."),
       "LANG"},
  });
  // Measurements (docs/benchmarks.md, "Console"); hidden from --help.
  QCommandLineOption bench("bench-affordance-view", "", "POINTS");
  bench.setFlags(QCommandLineOption::HiddenFromHelp);
  QCommandLineOption timing("report-timing");
  timing.setFlags(QCommandLineOption::HiddenFromHelp);
  p.addOption(bench);
  p.addOption(timing);
  p.addPositionalArgument(
      "DIR",
      QCoreApplication::translate("main", "Episode record folder to open (adarpg episode --out DIR, or File > Save)."),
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

// English is the source language; other languages come from the embedded .qm files. The
// language chosen in the menu last time applies unless --language says otherwise.
void installChosenLanguage(const QCommandLineParser& p) {
  const QString saved = QSettings().value(adarpg::settings::kLanguage).toString();
  const QLocale locale = p.isSet("language") ? QLocale(p.value("language"))
                         : saved.isEmpty()   ? QLocale::system()
                                             : QLocale(saved);
  adarpg::widgets::installLanguage(locale);
}

// The simulator's tasks, and with --object (`objectFile` not empty) that file's task built from
// it (its task in `objectTask`); nullopt, said on stderr, when the file or the built-in backends
// cannot be made.
std::optional<adarpg::widgets::ConsoleSetup> simulatorSetup(const QString& objectFile, std::string& objectTask) {
  adarpg::widgets::ConsoleSetup setup;
  // The window opens with the built-in backends (offline reasoner, embedded grounder, variant
  // full); those of the settings dialog are made once it shows, off the GUI thread (a TorchScript
  // grounder loads for many seconds). Where they cannot be made, the built-in ones stay and the
  // log says so: the settings are kept.
  try {
    setup.backends = adarpg::makeBackends(adarpg::BackendChoice{});
  } catch (const std::exception& e) {
    std::cerr << "adarpg-console: " << e.what() << "\n";
    return std::nullopt;
  }
  setup.config.variant = adarpg::BackendChoice{}.variant;
  setup.config.skills = adarpg::widgets::skillParamsFrom(QSettings());
  // --object: that file's task is built from it (checked here, so a bad file is named at once).
  adarpg::sim::SceneOptions objectScene;
  objectTask.clear();
  if (!objectFile.isEmpty()) {
    objectScene.objectFile = objectFile.toStdString();
    try {
      objectTask = adarpg::sim::inspectObjectFile(objectScene.objectFile, 0).task;
    } catch (const std::exception& e) {
      std::cerr << "adarpg-console: " << objectFile.toStdString() << ": " << e.what() << "\n";
      return std::nullopt;
    }
  }
  // The robot URL in Settings, read as each episode's scene is made, sends it to a robot.
  setup.environment = adarpg::widgets::robotOrSimulator(
      [objectScene, objectTask](const std::string& task, std::uint64_t s) -> std::unique_ptr<adarpg::Environment> {
        if (!objectTask.empty() && task == objectTask)
          return std::make_unique<adarpg::sim::SimScene>(task, s, objectScene);
        return std::make_unique<adarpg::sim::SimScene>(task, s);
      },
      [] { return std::make_shared<adarpg::sim::ArmSelfMask>(); });
  setup.modelLinks = adarpg::sim::modelLinkSource(); // Open object/URDF… in the annotate workspace
  setup.tasks.clear();
  for (const auto& t : adarpg::sim::simulatedTasks()) setup.tasks << QString::fromStdString(t);
  if (!objectTask.empty() && !setup.tasks.contains(QString::fromStdString(objectTask)))
    setup.tasks << QString::fromStdString(objectTask);
  return setup;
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

  installChosenLanguage(p);

  if (p.isSet("bench-affordance-view")) {
    const QJsonObject r = adarpg::widgets::benchAffordanceView(p.value("bench-affordance-view").toInt(), 60);
    std::cout << QJsonDocument(r).toJson(QJsonDocument::Compact).toStdString() << "\n";
    return r.contains("error") ? 2 : 0;
  }
  adarpg::console::LaunchRequest request;
  bool seedOk = true;
  request.seed = p.isSet("seed") ? p.value("seed").toULongLong(&seedOk) : 0;
  if (!seedOk) {
    std::cerr << "adarpg-console: --seed must be a non-negative integer\n";
    return 2;
  }
  std::string objectTask;
  auto setup = simulatorSetup(p.isSet("object") ? p.value("object") : QString(), objectTask);
  if (!setup) return 2;
  // --object alone starts an episode of the file's task, as --task would; a --task that names
  // another task is refused rather than quietly building the embedded object.
  if (!objectTask.empty() && p.isSet("task") && p.value("task").toStdString() != objectTask) {
    std::cerr << "adarpg-console: --object builds task '" << objectTask << "'; leave --task out or give that\n";
    return 2;
  }
  request.scripted = p.isSet("task") || p.isSet("seed") || p.isSet("run");
  if (const QStringList dirs = p.positionalArguments(); !dirs.isEmpty()) {
    if (request.scripted || dirs.size() > 1) {
      std::cerr << "adarpg-console: give one record folder, or --task/--seed/--run, not both\n";
      return 2;
    }
    request.folder = dirs.first();
  } else if (!objectTask.empty()) {
    request.scripted = true;
  }
  request.task = p.isSet("task")       ? p.value("task")
                 : !objectTask.empty() ? QString::fromStdString(objectTask)
                                       : QStringLiteral("bottle");
  request.run = p.isSet("run");
  if (p.isSet("screenshot")) request.screenshot = p.value("screenshot");
  request.quit = p.isSet("quit");
  request.reportTiming = p.isSet("report-timing");
  std::optional<adarpg::widgets::Workspace> workspace;
  if (p.isSet("workspace")) {
    workspace = adarpg::widgets::workspaceFromKey(p.value("workspace"));
    if (!workspace) {
      std::cerr << "adarpg-console: --workspace must be episode or annotate\n";
      return 2;
    }
    request.annotatePart = *workspace == adarpg::widgets::Workspace::Annotate;
  }

  adarpg::widgets::MainWindow window(std::move(*setup));
  if (workspace) window.workspaces()->switchTo(*workspace);
  window.show();
  adarpg::console::ConsoleLaunch launch(window, app, request, sinceStart);
  const QSettings stored;
  launch.start(adarpg::widgets::backendChoiceFrom(stored), adarpg::widgets::skillParamsFrom(stored));
  return app.exec();
}
