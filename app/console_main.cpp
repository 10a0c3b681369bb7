// adarpg-console: the operator console. Argument parsing and wiring only.
#include "EpisodeSession.h"
#include "MainWindow.h"
#include "SettingsKeys.h"
#include "SimScene.h"
#include "common/Error.h"
#include "episode/BackendFactory.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QPixmap>
#include <QSaveFile>
#include <QSurfaceFormat>
#include <QTimer>
#include <QTranslator>

#include <iostream>
#include <memory>

namespace {

// Must precede QApplication: GL views (VTK bridge) need a 3.2 core context with depth.
void setDefaultSurfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(f);
}

bool saveScreenshot(QWidget& window, const QString& path) {
  // Let pending layout requests run first, so the picture shows the final layout.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  QCoreApplication::processEvents();
  const QPixmap shot = window.grab();
  QSaveFile file(path); // atomic: a reader never sees a half-written PNG
  if (!file.open(QIODevice::WriteOnly) || !shot.save(&file, "PNG") || !file.commit()) {
    std::cerr << "adarpg-console: cannot write " << path.toStdString() << ": " << file.errorString().toStdString()
              << "\n";
    return false;
  }
  return true;
}

void describeOptions(QCommandLineParser& p) {
  p.setApplicationDescription(QCoreApplication::translate(
      "main", "Operator console for adaptive articulated-object manipulation.\n"
              "Backends: reasoner offline, grounder oracle, variant no-affordance."));
  p.addHelpOption();
  p.addVersionOption();
  p.addOptions({
      {"task", QCoreApplication::translate("main", "Start an episode of this task at launch."), "T"},
      {"seed", QCoreApplication::translate("main", "Seed of that episode (default 0)."), "S"},
      {"run", QCoreApplication::translate("main", "Run the episode to the end at launch.")},
      {"screenshot", QCoreApplication::translate("main", "Once the episode is idle, save the window as a PNG."), "FILE"},
      {"quit", QCoreApplication::translate("main", "Quit after that (exit status 3 if the episode could not run).")},
      {"language", QCoreApplication::translate("main", "User interface language, e.g. en or zh_CN (default: the system's)."), "LANG"},
  });
  p.addPositionalArgument("DIR", QCoreApplication::translate(
                                     "main", "Episode record folder to open (not supported yet; ignored)."),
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
  QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));
}

} // namespace

int main(int argc, char** argv) {
  if (onlyAsksForHelp(argc, argv)) {
    QCoreApplication app(argc, argv);
    nameApplication();
    QCommandLineParser p;
    describeOptions(p);
    p.process(app); // prints and exits
    return 0;
  }
  setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  nameApplication();
  QCommandLineParser p;
  describeOptions(p);
  p.process(app);

  // English is the source language; other languages come from the embedded .qm files.
  QTranslator translator;
  const QLocale locale = p.isSet("language") ? QLocale(p.value("language")) : QLocale::system();
  if (translator.load(locale, QStringLiteral("adarpg"), QStringLiteral("_"), QStringLiteral(":/i18n")))
    app.installTranslator(&translator);

  bool seedOk = true;
  const quint64 seed = p.isSet("seed") ? p.value("seed").toULongLong(&seedOk) : 0;
  if (!seedOk) {
    std::cerr << "adarpg-console: --seed must be a non-negative integer\n";
    return 2;
  }

  adarpg::widgets::ConsoleSetup setup;
  adarpg::BackendChoice choice; // offline reasoner, oracle grounder, no-affordance
  try {
    setup.backends = adarpg::makeBackends(choice);
  } catch (const adarpg::Error& e) {
    std::cerr << "adarpg-console: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
  setup.config.variant = choice.variant;
  setup.environment = [](const std::string& task, std::uint64_t s) -> std::unique_ptr<adarpg::Environment> {
    return std::make_unique<adarpg::sim::SimScene>(task, s);
  };
  setup.tasks.clear();
  for (const auto& t : adarpg::sim::simulatedTasks()) setup.tasks << QString::fromStdString(t);

  adarpg::widgets::MainWindow window(std::move(setup));
  window.show();

  const bool scripted = p.isSet("task") || p.isSet("seed") || p.isSet("run");
  const bool report = p.isSet("screenshot") || p.isSet("quit");
  const QString task = p.isSet("task") ? p.value("task") : QStringLiteral("bottle");
  if (scripted || report) {
    auto& session = window.session();
    // Once every queued request has finished, judge the outcome, save and maybe quit.
    auto conn = std::make_shared<QMetaObject::Connection>();
    *conn = QObject::connect(&session, &adarpg::widgets::EpisodeSession::busyChanged, &window, [&, conn](bool busy) {
      if (busy) return;
      QObject::disconnect(*conn); // once: later steps by the operator are not scripted
      const bool ran = session.hasEpisode() && !session.record().infrastructureFailure &&
                       (!p.isSet("run") || session.record().verdict.has_value());
      bool ok = ran;
      if (p.isSet("screenshot")) ok = saveScreenshot(window, p.value("screenshot")) && ok;
      if (p.isSet("quit")) QCoreApplication::exit(ran ? (ok ? 0 : 1) : 3);
    });
    QTimer::singleShot(0, &window, [&] {
      if (!scripted) {
        // Nothing to run: report on the window as it opened.
        if (p.isSet("screenshot") && !saveScreenshot(window, p.value("screenshot")) && p.isSet("quit"))
          QCoreApplication::exit(1);
        else if (p.isSet("quit"))
          QCoreApplication::exit(0);
        return;
      }
      window.startEpisode(task, seed);
      if (p.isSet("run")) session.runToEnd();
    });
  }
  return app.exec();
}
