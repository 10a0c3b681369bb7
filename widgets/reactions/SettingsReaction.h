#pragma once
/// File > Settings (Ctrl+,): shows SettingsDialog with the stored values, stores what the
/// operator accepts (QSettings, SettingsKeys.h) and makes the backends for new episodes. The
/// backends are made on a pool thread (a TorchScript grounder loads GroundingDINO and SAM for
/// many seconds), so the window keeps drawing and taking input; while they are made the
/// reaction is busy and the main window starts nothing. A backend that cannot be made keeps
/// the stored choice and says why in the log; episodes go on with the backends they had.
#include "core/episode/Episode.h"
#include "widgets/reactions/Reaction.h"

#include <functional>

namespace adarpg {
struct BackendChoice;
}

namespace adarpg::widgets {

class EpisodeSession;

/// Makes the backends of a choice (adarpg::makeBackends; tests pass a slower or failing one).
/// Called on a pool thread.
using BackendMaker = std::function<Backends(const BackendChoice&)>;

class SettingsReaction : public Reaction {
  Q_OBJECT
public:
  SettingsReaction(EpisodeSession& session, QWidget* dialogParent, BackendMaker make);
  void retranslate() override;
  /// The backends of the last apply() are being made.
  bool busy() const;

  /// Stores `choice` and `params` at once, then makes the backends off the GUI thread and
  /// hands them to the session (no dialog). When that is done, `applied` or `errorOccurred`
  /// is emitted, then `finished`, then `then` (if given) is called with the outcome, all on
  /// the GUI thread. Returns false, doing nothing, while a previous apply is still busy.
  bool apply(const BackendChoice& choice, const SkillParams& params, std::function<void(bool ok)> then = {});
  /// apply() without storing anything: the console's start-up, with the stored choice (which a
  /// newer build's values, read back as defaults, must not overwrite).
  bool adopt(const BackendChoice& choice, const SkillParams& params, std::function<void(bool ok)> then = {});

  /// apply() of the stored choice with `weights` as the part affordance weights (the annotation
  /// workbench's "Use for next episode"): new episodes score parts with them.
  bool applyAffordanceWeights(const QString& weights);

  /// Stores the robot URL (empty: the simulator in process) for the episodes started from now on.
  void applyRobotUrl(const QString& url);

Q_SIGNALS:
  /// The stored robot URL changed.
  void robotUrlChanged(const QString& url);
  /// New episodes will run with these.
  void applied(const adarpg::Backends& backends, const adarpg::EpisodeConfig& config);
  void errorOccurred(const QString& stage, const QString& message);
  void busyChanged(bool busy);
  /// The end of an apply(): whether the backends were made and handed to the session.
  void finished(bool ok);

protected:
  /// Shows the dialog; what the operator accepts is applied.
  void act() override;
  bool mayAct() const override { return !busy(); }

private:
  void setBusy(bool busy);

  EpisodeSession& session_;
  BackendMaker make_;
};

} // namespace adarpg::widgets
