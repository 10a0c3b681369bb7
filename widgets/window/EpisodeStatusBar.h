#pragma once
/// The status bar: the verdict as judged by the simulator, and which backends the episode
/// uses, so that stand-ins (offline reasoner, oracle grounder) are always visible.
#include "core/episode/Episode.h"

#include <QStatusBar>

#include <cstdint>
#include <map>
#include <optional>
#include <string>

class QLabel;

namespace adarpg::widgets {

class EpisodeStatusBar : public QStatusBar {
  Q_OBJECT
public:
  explicit EpisodeStatusBar(QWidget* parent = nullptr);

  /// Labels the backends before any episode exists.
  void showBackends(const Backends& backends, Variant variant);
  void showRecord(const EpisodeRecord& record, bool haveEpisode);

  /// The robot link's state line (RobotLink::text()); `alarm` shows it in red (a lost link).
  void showRobotLink(const QString& text, bool alarm = false);
  QString robotLinkText() const;

  QString verdictText() const;
  QString backendsText() const;

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();

  QLabel* verdict_ = nullptr;
  QLabel* backends_ = nullptr;
  QLabel* robot_ = nullptr;
  // What the labels show, kept so that a change of language can say it again.
  bool haveEpisode_ = false;
  std::string task_;
  std::uint64_t seed_ = 0;
  std::optional<Verdict> judged_;
  std::map<std::string, std::string> backendNames_;
  QString variant_;
};

} // namespace adarpg::widgets
