#pragma once
/// The annotation workbench's "Retrain and compare": the training dialog (Tools > Train
/// affordance model) opened on the part set the workbench saves into, new parts included, with
/// a weights file of its own beside that folder; when the training finishes, the comparison
/// dialog scores the new weights beside those in use on a held-out part set. Both run off the
/// GUI thread with progress and cancel.
#include <QObject>
#include <QString>

class QWidget;

namespace adarpg::widgets {

class AffordanceComparisonDialog;
class AffordanceTrainingDialog;

class RetrainCompare : public QObject {
  Q_OBJECT
public:
  /// The dialogs are made on first use, as children of `dialogParent`.
  explicit RetrainCompare(QWidget* dialogParent);

  /// Opens the training dialog on the part set `dir` (not started: the operator may change the
  /// epochs first). Returns it.
  AffordanceTrainingDialog* open(const QString& dir);
  /// The weights file a retraining on `dir` writes: "<dir>_part_affordance_<time>.pt" beside the
  /// folder, new each time, so that the weights in use are never overwritten.
  static QString weightsFileFor(const QString& dir);

  /// Null until first used.
  AffordanceTrainingDialog* trainingDialog() const { return training_; }
  AffordanceComparisonDialog* comparisonDialog() const { return comparison_; }
  /// Opens the comparison of `retrained` with the weights in use; compares at once when a
  /// held-out part set is known.
  AffordanceComparisonDialog* compare(const QString& retrained);

Q_SIGNALS:
  /// "Use for next episode": `weights` are stored as the part affordance weights.
  void weightsChosen(const QString& weights);

private:
  QWidget* parent_;
  AffordanceTrainingDialog* training_ = nullptr;
  AffordanceComparisonDialog* comparison_ = nullptr;
};

} // namespace adarpg::widgets
