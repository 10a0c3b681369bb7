#include "app/ConsoleLaunch.h"

#include "widgets/measure/EventLoopProbe.h"
#include "widgets/measure/TimedApplication.h"
#include "widgets/reactions/AnnotatePartReaction.h"
#include "widgets/reactions/RecordFolderReaction.h"
#include "widgets/reactions/SettingsReaction.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/window/MainWindow.h"
#include "widgets/window/WindowScreenshot.h"

#include <QAction>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QJsonDocument>
#include <QTimer>
#include <QWindow>

#include <iostream>

namespace adarpg::console {
namespace {

// Runs `work` once the window is on screen: after its first expose, and after the window
// system has taken the paint that expose caused (QGuiApplication::sync, a round trip to the X
// server). So what the command line asks for at launch starts on a drawn window, as an
// operator would start it, and the first paint, whose upload the server is still copying
// when the next repaint asks for the image back, is start-up, not a stall of a running episode.
class FirstPaint : public QObject {
public:
  FirstPaint(QWidget& window, std::function<void()> work, QObject* parent) : QObject(parent), work_(std::move(work)) {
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

void sayError(const QString& message) { std::cerr << "adarpg-console: " << message.toStdString() << "\n"; }

} // namespace

ConsoleLaunch::ConsoleLaunch(widgets::MainWindow& window, widgets::TimedApplication& app, LaunchRequest request,
                             QElapsedTimer sinceStart)
    : window_(window), app_(app), request_(std::move(request)), sinceStart_(sinceStart) {}

ConsoleLaunch::~ConsoleLaunch() = default;

void ConsoleLaunch::start(const BackendChoice& stored, const SkillParams& params) {
  // The stored backends: a failure is said on stderr too, and what starts at launch waits for them.
  auto* settings = window_.settingsReaction();
  auto startupErrors = std::make_shared<QMetaObject::Connection>(
      connect(settings, &widgets::SettingsReaction::errorOccurred, this,
              [](const QString&, const QString& message) { sayError(message); }));
  settings->adopt(stored, params, [startupErrors](bool) { QObject::disconnect(*startupErrors); });

  probe_ = std::make_unique<widgets::EventLoopProbe>(window_.session());
  app_.setTiming(request_.reportTiming);
  if (request_.reportTiming)
    QTimer::singleShot(0, this, [this] {
      // The first turn of the event loop after show(): the window is drawn and takes input.
      std::cerr << "{\"startup_ms\": " << sinceStart_.nsecsElapsed() / 1e6 << "}\n";
    });

  if (!request_.folder.isEmpty()) return openFolder();
  if (!request_.scripted && !request_.screenshot && !request_.quit) return;
  new FirstPaint(
      window_,
      [this] {
        if (request_.reportTiming) std::cerr << "{\"window_painted_ms\": " << sinceStart_.nsecsElapsed() / 1e6 << "}\n";
        onceBackendsStand([this] { startEpisode(); });
      },
      this);
}

void ConsoleLaunch::whenSessionIdle(std::function<void()> work) {
  auto& session = window_.session();
  if (!session.busy()) return work();
  auto conn = std::make_shared<QMetaObject::Connection>();
  *conn = connect(&session, &widgets::EpisodeSession::busyChanged, this, [conn, work](bool busy) {
    if (busy) return;
    QObject::disconnect(*conn);
    work();
  });
}

void ConsoleLaunch::onceBackendsStand(std::function<void()> work) {
  auto* settings = window_.settingsReaction();
  if (!settings->busy()) return whenSessionIdle(work);
  connect(
      settings, &widgets::SettingsReaction::finished, this, [this, work](bool) { whenSessionIdle(work); },
      Qt::SingleShotConnection);
}

void ConsoleLaunch::openFolder() {
  // --screenshot and --quit apply once the folder is shown (or failed).
  auto* folders = window_.recordFolders();
  connect(folders, &widgets::RecordFolderReaction::opened, this, [this] {
    annotateThePart();
    const bool ok = !request_.screenshot || saveScreenshot();
    if (request_.quit) QCoreApplication::exit(ok ? 0 : 1);
  });
  connect(folders, &widgets::RecordFolderReaction::errorOccurred, this, [this](const QString&, const QString& message) {
    sayError(message);
    if (request_.quit) QCoreApplication::exit(3);
  });
  onceBackendsStand([folders, dir = request_.folder] { folders->openFolder(dir); });
}

void ConsoleLaunch::startEpisode() {
  if (!request_.scripted) {
    // Nothing to run: report on the window as it opened.
    if (request_.screenshot && !saveScreenshot() && request_.quit)
      QCoreApplication::exit(1);
    else if (request_.quit)
      QCoreApplication::exit(0);
    return;
  }
  window_.startEpisode(request_.task, request_.seed);
  if (request_.run) window_.session().runToEnd();
  whenSessionIdle([this] { reportOutcome(); }); // once: later steps by the operator are not scripted
}

void ConsoleLaunch::reportOutcome() {
  const auto& session = window_.session();
  const bool ran = session.hasEpisode() && !session.record().infrastructureFailure &&
                   (!request_.run || session.record().verdict.has_value());
  bool ok = ran;
  if (ran) annotateThePart();
  if (request_.screenshot) ok = saveScreenshot() && ok;
  if (request_.reportTiming) {
    QJsonObject r = probe_->report();
    r.insert("slowest_events", app_.slowestEvents());
    std::cerr << QJsonDocument(r).toJson(QJsonDocument::Compact).toStdString() << "\n";
  }
  if (request_.quit) QCoreApplication::exit(ran ? (ok ? 0 : 1) : 3);
}

void ConsoleLaunch::annotateThePart() {
  if (!request_.annotatePart) return;
  QAction* annotate = window_.annotatePart()->action();
  if (annotate->isEnabled())
    annotate->trigger();
  else
    sayError(QStringLiteral("--workspace annotate: %1").arg(annotate->toolTip()));
}

bool ConsoleLaunch::saveScreenshot() {
  QString error;
  if (widgets::saveWindowScreenshot(window_, *request_.screenshot, &error)) return true;
  sayError(error);
  return false;
}

} // namespace adarpg::console
