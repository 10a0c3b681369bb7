#pragma once
/// What adarpg-console's command line asks for at launch, done as an operator would do it:
/// once the window is drawn and the stored backends stand, open a record folder, or start an
/// episode of a task and seed (and run it to the end); once that is done, save the window as a
/// PNG, print the timing report and quit. Failures are said on stderr.
#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace adarpg {
struct BackendChoice;
struct SkillParams;
} // namespace adarpg

namespace adarpg::widgets {
class EventLoopProbe;
class MainWindow;
class TimedApplication;
} // namespace adarpg::widgets

namespace adarpg::console {

/// The launch options of the command line (console_main.cpp).
struct LaunchRequest {
  QString folder;        ///< a record folder to open (DIR); empty for none
  bool scripted = false; ///< --task, --seed or --run: an episode starts
  QString task;          ///< its task
  quint64 seed = 0;
  bool run = false;                  ///< run it to the end
  std::optional<QString> screenshot; ///< save the window as a PNG here once idle
  bool quit = false;
  bool reportTiming = false; ///< start-up times and the event-loop report on stderr
  /// --workspace annotate: the episode's (or the record's) part cloud is opened in the
  /// workbench once the episode is idle (the folder open), before the screenshot.
  bool annotatePart = false;
};

class ConsoleLaunch : public QObject {
  Q_OBJECT
public:
  /// `sinceStart` runs from the process's start, for the timing report.
  ConsoleLaunch(widgets::MainWindow& window, widgets::TimedApplication& app, LaunchRequest request,
                QElapsedTimer sinceStart);
  ~ConsoleLaunch() override;

  /// Makes the stored backends (a failure said on stderr too), then starts what the request
  /// asks for once they stand. Call after the window is shown.
  void start(const BackendChoice& stored, const SkillParams& params);

private:
  /// Runs `work` once the session is idle (at once when it already is).
  void whenSessionIdle(std::function<void()> work);
  /// Runs `work` once the backends stand and the session has taken them (it is idle again).
  void onceBackendsStand(std::function<void()> work);
  void openFolder();
  /// Starts the episode, or with nothing to run reports on the window as it opened.
  void startEpisode();
  /// Once the episode's requests have finished: judges the outcome, saves and maybe quits.
  void reportOutcome();
  bool saveScreenshot();
  /// With annotatePart, Annotate this part on the window as it stands.
  void annotateThePart();

  widgets::MainWindow& window_;
  widgets::TimedApplication& app_;
  LaunchRequest request_;
  QElapsedTimer sinceStart_;
  std::unique_ptr<widgets::EventLoopProbe> probe_;
};

} // namespace adarpg::console
