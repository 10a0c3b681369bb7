#pragma once
/// A benchmark result (`adarpg bench --json`, or its merged shards) as a table per task
/// (episodes, successes, success rate with its spread over repeats, median wall time,
/// failure reasons) beside a bar chart of the success rates (Qt Charts), under the exact
/// configuration the result names: the backend of every stage and the content hashes.
#include "core/episode/BenchTable.h"

#include <QString>
#include <QWidget>

class QBarSet;
class QChart;
class QLabel;
class QTableWidget;

namespace adarpg::widgets {

class BenchmarkPanel : public QWidget {
  Q_OBJECT
public:
  enum Column { TaskColumn, EpisodesColumn, SuccessesColumn, RateColumn, StdColumn, WallColumn, FailuresColumn };

  explicit BenchmarkPanel(QWidget* parent = nullptr);

  /// Shows `result`; `origin` names where it came from (shown above the table).
  void showResult(const BenchResult& result, const QString& origin);
  /// Reads a result file and shows it. On failure returns false, leaves the panel as it was
  /// and says why in `error`, naming the file.
  bool load(const QString& path, QString* error);

  QTableWidget* table() const { return table_; }
  /// The configuration as shown, one "key: value" line each (for tests).
  QString configurationText() const;
  /// The success rate of each task's bar, in table order (for tests).
  QList<double> barValues() const;

private:
  QLabel* origin_ = nullptr;
  QLabel* configuration_ = nullptr;
  QTableWidget* table_ = nullptr;
  QChart* chart_ = nullptr;
  QBarSet* rates_ = nullptr;
};

} // namespace adarpg::widgets
