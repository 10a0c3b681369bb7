#include "widgets/window/EpisodeStatusBar.h"

#include "widgets/views/StatusLine.h"

#include <QEvent>
#include <QLabel>

namespace adarpg::widgets {
namespace {

QString backendsLine(const std::map<std::string, std::string>& names, const QString& variant) {
  QStringList parts;
  for (const char* key : {"reasoner", "grounder", "segmenter", "affordance"}) {
    const auto it = names.find(key);
    if (it != names.end())
      parts << QStringLiteral("%1: %2").arg(QString::fromUtf8(key), QString::fromStdString(it->second));
  }
  parts << EpisodeStatusBar::tr("variant: %1").arg(variant);
  return parts.join(QStringLiteral(", "));
}

} // namespace

EpisodeStatusBar::EpisodeStatusBar(QWidget* parent) : QStatusBar(parent) {
  setObjectName(QStringLiteral("statusBar"));
  // The verdict and the backends line take the width they need while the window has it, and are
  // cut (with an ellipsis, the whole line in the tool tip) rather than widen the window.
  verdict_ = new StatusLine(QStringLiteral("verdictLabel"), 180, this);
  verdict_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  backends_ = new StatusLine(QStringLiteral("backendsLabel"), 160, this);
  backends_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  robot_ = new QLabel(this);
  robot_->setObjectName(QStringLiteral("robotLinkLabel"));
  addPermanentWidget(robot_);
  addPermanentWidget(verdict_);
  addPermanentWidget(backends_);
  showRecord({}, false);
}

void EpisodeStatusBar::showBackends(const Backends& b, Variant variant) {
  std::map<std::string, std::string> names;
  if (b.reasoner) names["reasoner"] = b.reasoner->name();
  if (b.grounder) names["grounder"] = b.grounder->name();
  if (b.segmenter) names["segmenter"] = b.segmenter->name();
  if (b.affordance) names["affordance"] = b.affordance->name();
  backendNames_ = std::move(names);
  variant_ = QString::fromUtf8(toString(variant));
  retranslate();
}

void EpisodeStatusBar::showRecord(const EpisodeRecord& r, bool haveEpisode) {
  if (haveEpisode && !r.backends.empty()) {
    backendNames_ = r.backends;
    variant_ = QString::fromUtf8(toString(r.variant));
    QStringList all;
    for (const auto& [stage, name] : r.backends)
      all << QStringLiteral("%1: %2").arg(QString::fromStdString(stage), QString::fromStdString(name));
    backends_->setToolTip(all.join(QLatin1Char('\n')));
  }
  haveEpisode_ = haveEpisode;
  task_ = r.task;
  seed_ = r.seed;
  judged_ = r.verdict;
  retranslate();
}

void EpisodeStatusBar::retranslate() {
  if (!variant_.isEmpty()) {
    backends_->setText(backendsLine(backendNames_, variant_));
    if (!haveEpisode_) backends_->setToolTip(backends_->text());
  }
  if (!haveEpisode_) {
    verdict_->setText(tr("No episode"));
    verdict_->setStyleSheet({});
  } else if (!judged_) {
    verdict_->setText(tr("%1, seed %2: not judged yet").arg(QString::fromStdString(task_)).arg(seed_));
    verdict_->setStyleSheet({});
  } else {
    const Verdict& v = *judged_;
    verdict_->setText(tr("Simulator verdict: %1, %2 %3 (needs > %4)")
                          .arg(v.success ? tr("SUCCESS") : tr("FAILURE"), QString::fromStdString(v.quantity))
                          .arg(v.progress, 0, 'g', 3)
                          .arg(v.threshold, 0, 'g', 3));
    verdict_->setStyleSheet(v.success ? QStringLiteral("color: #067d17; font-weight: bold")
                                      : QStringLiteral("color: #c00000; font-weight: bold"));
  }
}

void EpisodeStatusBar::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QStatusBar::changeEvent(event);
}

void EpisodeStatusBar::showRobotLink(const QString& text, bool alarm) {
  robot_->setText(text);
  robot_->setStyleSheet(alarm ? QStringLiteral("color: #c00000") : QString());
}

QString EpisodeStatusBar::robotLinkText() const { return robot_->text(); }

QString EpisodeStatusBar::verdictText() const { return verdict_->text(); }

QString EpisodeStatusBar::backendsText() const { return backends_->text(); }

} // namespace adarpg::widgets
