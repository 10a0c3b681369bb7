#pragma once
/// Retrained part affordance weights beside the ones in use: point F1 per category on a
/// held-out part set (parts not trained on), in a table, computed off the GUI thread with
/// progress and cancel (AffordanceComparisonJob, as `adarpg affordance eval --data DIR
/// --weights A --weights B`). "Use for next episode" makes the retrained weights the console's
/// part affordance weights (Settings) for the episodes started from then on.
#include <QDialog>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace adarpg::widgets {

class AffordanceComparisonJob;

class AffordanceComparisonDialog : public QDialog {
  Q_OBJECT
public:
  explicit AffordanceComparisonDialog(QWidget* parent = nullptr);
  ~AffordanceComparisonDialog() override;

  /// The weights in use (empty: the embedded ones) and the retrained ones.
  void setWeights(const QString& current, const QString& retrained);
  void setHeldOutDir(const QString& dir);
  QString heldOutDir() const;
  AffordanceComparisonJob* job() const { return job_; }
  /// Category, parts, F1 in use, F1 retrained, change: one row per category and "all".
  QTableWidget* table() const { return table_; }
  QPushButton* useButton() const { return use_; }
  QString statusText() const;

public Q_SLOTS:
  /// Scores the held-out set with both weights files (remembering the folder).
  void compare();
  void cancelComparison();
  /// Stores the retrained weights as the part affordance weights; useForNextEpisode() follows.
  void useRetrained();

Q_SIGNALS:
  /// The operator chose `weights` for the episodes from now on (stored already); the console
  /// remakes its backends with them.
  void useForNextEpisode(const QString& weights);

private:
  void showResult();
  void updateButtons();

  AffordanceComparisonJob* job_ = nullptr;
  QLineEdit* current_ = nullptr;
  QLineEdit* retrained_ = nullptr;
  QLineEdit* heldOut_ = nullptr;
  QPushButton* compare_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* use_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QTableWidget* table_ = nullptr;
  bool compared_ = false; ///< the table is for the weights shown
};

} // namespace adarpg::widgets
