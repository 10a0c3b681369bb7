#pragma once
/// The status bar: the verdict as judged by the simulator, and which backends the episode
/// uses, so that stand-ins (offline reasoner, oracle grounder) are always visible.
#include "episode/Episode.h"

#include <QStatusBar>

class QLabel;

namespace adarpg::widgets {

class EpisodeStatusBar : public QStatusBar {
  Q_OBJECT
public:
  explicit EpisodeStatusBar(QWidget* parent = nullptr);

  /// Labels the backends before any episode exists.
  void showBackends(const Backends& backends, Variant variant);
  void showRecord(const EpisodeRecord& record, bool haveEpisode);

  QString verdictText() const;
  QString backendsText() const;

private:
  QLabel* verdict_ = nullptr;
  QLabel* backends_ = nullptr;
};

} // namespace adarpg::widgets
