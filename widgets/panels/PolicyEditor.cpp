#include "widgets/panels/PolicyEditor.h"
#include "widgets/panels/PythonHighlighter.h"

#include <algorithm>

#include <QFontDatabase>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QScrollBar>
#include <QTextBlock>
#include <QToolTip>

namespace adarpg::widgets {
namespace {

constexpr int kIndent = 4; // spaces a Tab inserts, as PEP 8 writes Python

// The gutter only forwards painting to the editor, which knows the block geometry.
class Gutter : public QWidget {
public:
  explicit Gutter(PolicyEditor* editor) : QWidget(editor), editor_(editor) {}
  QSize sizeHint() const override { return {editor_->gutterWidth(), 0}; }

protected:
  void paintEvent(QPaintEvent* event) override { editor_->paintGutter(event); }
  bool event(QEvent* e) override {
    if (e->type() == QEvent::ToolTip) {
      auto* help = static_cast<QHelpEvent*>(e);
      const QString message = editor_->errorMessageAt(help->pos().y());
      if (message.isEmpty())
        QToolTip::hideText();
      else
        QToolTip::showText(help->globalPos(), message, this);
      return true;
    }
    return QWidget::event(e);
  }

private:
  PolicyEditor* editor_;
};

} // namespace

PolicyEditor::PolicyEditor(QWidget* parent) : QPlainTextEdit(parent) {
  setObjectName(QStringLiteral("policyEditor"));
  setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  setLineWrapMode(QPlainTextEdit::NoWrap);
  setTabStopDistance(kIndent * fontMetrics().horizontalAdvance(QLatin1Char(' ')));
  gutter_ = new Gutter(this);
  highlighter_ = new PythonHighlighter(document());

  connect(this, &QPlainTextEdit::blockCountChanged, this, &PolicyEditor::updateGutterWidth);
  connect(this, &QPlainTextEdit::updateRequest, this, &PolicyEditor::updateGutter);
  connect(this, &QPlainTextEdit::cursorPositionChanged, this, &PolicyEditor::updateSelections);
  connect(this, &QPlainTextEdit::textChanged, this, [this] {
    // An edit may move the lines the marks name; re-highlighting (no edit) also signals here.
    if (!errors_.isEmpty() && toPlainText() != errorsFor_) errors_.clear();
    updateSelections();
  });
  updateGutterWidth();
  updateSelections();
  retranslate();
}

void PolicyEditor::retranslate() { setPlaceholderText(tr("The policy code appears here after the plan stage.")); }

void PolicyEditor::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QPlainTextEdit::changeEvent(event);
}

int PolicyEditor::gutterWidth() const {
  int digits = 1;
  for (int n = std::max(1, blockCount()); n >= 10; n /= 10) ++digits;
  return 12 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * std::max(3, digits);
}

void PolicyEditor::updateGutterWidth() { setViewportMargins(gutterWidth(), 0, 0, 0); }

void PolicyEditor::updateGutter(const QRect& rect, int dy) {
  if (dy)
    gutter_->scroll(0, dy);
  else
    gutter_->update(0, rect.y(), gutter_->width(), rect.height());
  if (rect.contains(viewport()->rect())) updateGutterWidth();
}

void PolicyEditor::resizeEvent(QResizeEvent* event) {
  QPlainTextEdit::resizeEvent(event);
  const QRect cr = contentsRect();
  gutter_->setGeometry(QRect(cr.left(), cr.top(), gutterWidth(), cr.height()));
}

void PolicyEditor::keyPressEvent(QKeyEvent* event) {
  // Python is indentation-sensitive: a Tab character next to spaces is a trap.
  if (event->key() == Qt::Key_Tab && !(event->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) &&
      !textCursor().hasSelection()) {
    const int column = textCursor().positionInBlock();
    insertPlainText(QString(kIndent - column % kIndent, QLatin1Char(' ')));
    return;
  }
  QPlainTextEdit::keyPressEvent(event);
}

void PolicyEditor::setErrorMarks(const std::vector<PolicyIssue>& issues) {
  const bool anyLine = std::any_of(issues.begin(), issues.end(), [](const PolicyIssue& i) { return i.line > 0; });
  if (!anyLine && errors_.isEmpty()) return; // every stage shows the record: no repaint for nothing
  errors_.clear();
  errorsFor_ = toPlainText();
  for (const PolicyIssue& i : issues) {
    if (i.line <= 0 || i.line > blockCount()) continue;
    QString& m = errors_[i.line];
    m += (m.isEmpty() ? QString() : QStringLiteral("\n")) + QString::fromStdString(i.message);
  }
  updateSelections();
  if (!errors_.isEmpty()) { // bring the first one into view, as for the executing line
    const QTextBlock b = document()->findBlockByNumber(errors_.firstKey() - 1);
    const QRectF g = blockBoundingGeometry(b).translated(contentOffset());
    if (g.top() < 0 || g.bottom() > viewport()->height())
      verticalScrollBar()->setValue(std::max(0, b.firstLineNumber() - 3));
  }
}

QString PolicyEditor::errorMessageAt(int y) const {
  const QTextBlock b = cursorForPosition(QPoint(0, y)).block();
  return b.isValid() ? errors_.value(b.blockNumber() + 1) : QString();
}

bool PolicyEditor::viewportEvent(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const QString message = errorMessageAt(help->pos().y());
    if (message.isEmpty())
      QToolTip::hideText();
    else
      QToolTip::showText(help->globalPos(), message, viewport());
    return true;
  }
  return QPlainTextEdit::viewportEvent(event);
}

void PolicyEditor::paintGutter(QPaintEvent* event) {
  QPainter p(gutter_);
  p.fillRect(event->rect(), palette().color(QPalette::AlternateBase));
  QTextBlock block = firstVisibleBlock();
  int number = block.blockNumber() + 1;
  int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
  int bottom = top + qRound(blockBoundingRect(block).height());
  const int current = textCursor().blockNumber() + 1;
  while (block.isValid() && top <= event->rect().bottom()) {
    if (block.isVisible() && bottom >= event->rect().top()) {
      QFont f = font();
      const bool error = errors_.contains(number);
      f.setBold(number == current || number == executingLine_ || error);
      p.setFont(f);
      p.setPen(error                      ? QColor(0xd0, 0x00, 0x00)
               : number == executingLine_ ? QColor(0xc0, 0x39, 0x00)
                                          : palette().color(QPalette::PlaceholderText));
      p.drawText(0, top, gutter_->width() - 6, fontMetrics().height(), Qt::AlignRight, QString::number(number));
    }
    block = block.next();
    top = bottom;
    bottom = top + qRound(blockBoundingRect(block).height());
    ++number;
  }
}

void PolicyEditor::markExecutingLine(int line) {
  if (line == executingLine_) return;
  executingLine_ = line;
  updateSelections();
  if (line > 0) {
    // Keep the executing line in view without moving the operator's cursor.
    const QTextBlock b = document()->findBlockByNumber(line - 1);
    if (b.isValid()) {
      const QRectF g = blockBoundingGeometry(b).translated(contentOffset());
      if (g.top() < 0 || g.bottom() > viewport()->height())
        verticalScrollBar()->setValue(std::max(0, b.firstLineNumber() - 3));
    }
  }
  gutter_->update();
}

void PolicyEditor::updateSelections() {
  QList<QTextEdit::ExtraSelection> selections;
  if (document()->isEmpty()) { // a shaded line would hide the placeholder text
    setExtraSelections(selections);
    return;
  }
  QTextEdit::ExtraSelection cursorLine;
  cursorLine.format.setBackground(palette().color(QPalette::AlternateBase));
  cursorLine.format.setProperty(QTextFormat::FullWidthSelection, true);
  cursorLine.cursor = textCursor();
  cursorLine.cursor.clearSelection();
  selections << cursorLine;
  if (executingLine_ > 0) {
    const QTextBlock b = document()->findBlockByNumber(executingLine_ - 1);
    if (b.isValid()) {
      QTextEdit::ExtraSelection exec;
      exec.format.setBackground(QColor(255, 220, 160));
      exec.format.setProperty(QTextFormat::FullWidthSelection, true);
      exec.cursor = QTextCursor(b);
      selections << exec;
    }
  }
  for (auto it = errors_.cbegin(); it != errors_.cend(); ++it) {
    const QTextBlock b = document()->findBlockByNumber(it.key() - 1);
    if (!b.isValid()) continue;
    QTextEdit::ExtraSelection error;
    error.format.setBackground(QColor(255, 200, 200));
    error.format.setProperty(QTextFormat::FullWidthSelection, true);
    error.cursor = QTextCursor(b);
    selections << error;
  }
  setExtraSelections(selections);
  gutter_->update();
}

} // namespace adarpg::widgets
