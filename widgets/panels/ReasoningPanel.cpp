#include "widgets/panels/ReasoningPanel.h"

#include "widgets/panels/DescriptionPanel.h"

#include <QEvent>
#include <QLabel>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace adarpg::widgets {
namespace {

/// Latest timing of `s` in milliseconds, or a negative number when it has not run.
double msOf(const EpisodeRecord& r, Stage s) {
  double ms = -1;
  for (const auto& t : r.timings)
    if (t.stage == s) ms = t.ms;
  return ms;
}

/// The latest exchange of `stage` with the reasoner, or null when it made none.
const TextExchange* reasonerExchange(const EpisodeRecord& r, const char* stage) {
  const auto reasoner = r.backends.find("reasoner");
  const TextExchange* found = nullptr;
  for (const auto& x : r.exchanges)
    if (x.stage == stage && (reasoner == r.backends.end() || x.backend == reasoner->second)) found = &x;
  return found;
}

QString backendOf(const EpisodeRecord& r, const char* stage) {
  const auto it = r.backends.find(stage);
  return it == r.backends.end() ? QStringLiteral("-") : QString::fromStdString(it->second);
}

} // namespace

ReasoningPanel::ReasoningPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("reasoningPanel"));
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("reasoningSummary"));
  summary_->setWordWrap(true);
  summary_->setTextFormat(Qt::RichText);
  sentTitle_ = new QLabel(this);
  sent_ = new QPlainTextEdit(this);
  sent_->setObjectName(QStringLiteral("promptSentView"));
  sent_->setReadOnly(true);
  sent_->setMaximumHeight(90);
  descriptionTitle_ = new QLabel(this);
  description_ = new DescriptionPanel(this);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(summary_);
  layout->addWidget(sentTitle_);
  layout->addWidget(sent_);
  layout->addWidget(descriptionTitle_);
  layout->addWidget(description_, 1);
  retranslate();
}

void ReasoningPanel::showRecord(const EpisodeRecord& r) {
  shown_.task = r.task;
  shown_.instruction = r.instruction;
  shown_.backends = r.backends;
  shown_.timings = r.timings;
  shown_.groundingPrompt = r.groundingPrompt;
  shown_.codeSource = r.codeSource;
  shown_.exchanges = r.exchanges;
  description_->showRecord(r);
  retranslate();
}

QString ReasoningPanel::summaryText() const { return summary_->text(); }

void ReasoningPanel::retranslate() {
  sentTitle_->setText(tr("Instruction and prompts sent"));
  descriptionTitle_->setText(tr("Part description (edit, then apply to ground it again)"));
  const EpisodeRecord& r = shown_;
  const auto ms = [&](Stage s) {
    const double v = msOf(r, s);
    return v < 0 ? tr("not run") : tr("%1 ms").arg(v, 0, 'f', 1);
  };
  // Who answered a reasoning stage, and what it cost: the model's own name, the tokens the
  // server counted and the time to its answer. The offline reasoner counts no tokens.
  const auto answer = [&](Stage s) -> QString {
    const TextExchange* x = reasonerExchange(r, toString(s));
    if (!x) return msOf(r, s) < 0 ? tr("not run") : tr("%1 (no reasoner call)").arg(ms(s));
    QString who = QString::fromStdString(x->backend).toHtmlEscaped();
    if (!x->model.empty()) who += tr(" (model %1)").arg(QString::fromStdString(x->model).toHtmlEscaped());
    QString tokens;
    if (x->promptTokens >= 0 || x->completionTokens >= 0) {
      const auto n = [](int v) { return v < 0 ? QStringLiteral("?") : QString::number(v); };
      tokens = tr("%1 prompt + %2 completion tokens").arg(n(x->promptTokens), n(x->completionTokens));
    } else {
      tokens = x->backend == "offline" ? tr("offline, no tokens") : tr("no token counts in the reply");
    }
    const QString latency = x->latencyMs >= 0 ? tr("answer in %1 ms").arg(x->latencyMs, 0, 'f', 0)
                                              : tr("stage %1").arg(ms(s));
    return tr("%1: %2, %3").arg(who, tokens, latency);
  };
  summary_->setText(
      tr("<b>Describe</b> %1<br><b>Plan</b> %2<br><b>Grounder</b> %3 &mdash; %4"
         "<br><b>Code from</b> %5")
          .arg(answer(Stage::Describe), answer(Stage::Plan), backendOf(r, "grounder").toHtmlEscaped(), ms(Stage::Ground),
               r.codeSource.empty() ? QStringLiteral("-") : QString::fromStdString(r.codeSource).toHtmlEscaped()));
  QString sent;
  if (!r.instruction.empty()) sent += tr("Instruction: %1").arg(QString::fromStdString(r.instruction));
  if (!r.groundingPrompt.empty())
    sent += QStringLiteral("\n") + tr("Sent to the grounder: %1").arg(QString::fromStdString(r.groundingPrompt));
  if (const TextExchange* x = reasonerExchange(r, toString(Stage::Describe)))
    sent += QStringLiteral("\n") + tr("Sent to the reasoner (describe):\n%1").arg(QString::fromStdString(x->sent));
  // The plan stage's answer is the code in the policy editor; what was asked for it is here.
  if (const TextExchange* x = reasonerExchange(r, toString(Stage::Plan)))
    sent += QStringLiteral("\n\n") + tr("Sent to the reasoner (plan):\n%1").arg(QString::fromStdString(x->sent));
  sent_->setPlainText(sent);
}

void ReasoningPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

} // namespace adarpg::widgets
