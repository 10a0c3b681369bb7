#include "widgets/panels/LogPanel.h"
#include "core/common/PrintableText.h"

#include <QFontDatabase>
#include <QTime>

namespace adarpg::widgets {

namespace {
constexpr int kMaxLines = 5000; // a long bench session must not grow the log without bound
}

LogPanel::LogPanel(QWidget* parent) : QPlainTextEdit(parent) {
  setObjectName(QStringLiteral("logView"));
  setReadOnly(true);
  setMaximumBlockCount(kMaxLines);
  setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  setLineWrapMode(QPlainTextEdit::WidgetWidth);
}

void LogPanel::appendError(const QString& stage, const QString& message) { appendLine(stage, message, true); }

void LogPanel::appendInfo(const QString& stage, const QString& message) { appendLine(stage, message, false); }

void LogPanel::appendLine(const QString& stage, const QString& rawMessage, bool error) {
  // The message may come from a policy or a model: control characters are shown, not obeyed.
  const QString message = QString::fromStdString(printable(rawMessage.toStdString(), true));
  const QString time = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
  const QString text = error ? tr("%1  error in %2: %3").arg(time, stage, message)
                             : tr("%1  %2: %3").arg(time, stage, message);
  // Rich text only for the colour; the message itself is escaped.
  const QString colour = error ? QStringLiteral("#c00000") : palette().color(QPalette::Text).name();
  appendHtml(
      QStringLiteral("<span style=\"color:%1; white-space:pre-wrap\">%2</span>").arg(colour, text.toHtmlEscaped()));
}

} // namespace adarpg::widgets
