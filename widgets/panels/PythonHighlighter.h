#pragma once
/// A small Python highlighter for policy code: keywords, strings (triple-quoted ones across
/// lines), comments, numbers, and the skill API names in their own colour so that every
/// call to the robot stands out.
#include <QSet>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace adarpg::widgets {

class PythonHighlighter : public QSyntaxHighlighter {
  Q_OBJECT
public:
  explicit PythonHighlighter(QTextDocument* document);

  /// The names of the skill API (docs/skill-api.md), highlighted distinctly.
  static const QSet<QString>& skillNames();

protected:
  void highlightBlock(const QString& text) override;

private:
  enum BlockState { Normal = 0, InSingleTriple = 1, InDoubleTriple = 2 };
  /// Formats a string starting at `quote` and returns the index just past it.
  int string(const QString& text, int start, int quote);

  QTextCharFormat keyword_, builtin_, skill_, string_, comment_, number_, definition_;
};

} // namespace adarpg::widgets
