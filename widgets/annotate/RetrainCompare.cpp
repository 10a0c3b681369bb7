#include "widgets/annotate/RetrainCompare.h"

#include "widgets/dialogs/AffordanceComparisonDialog.h"
#include "widgets/dialogs/AffordanceTrainingDialog.h"
#include "widgets/session/AffordanceTrainingJob.h"
#include "widgets/session/SettingsKeys.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QWidget>

namespace adarpg::widgets {

RetrainCompare::RetrainCompare(QWidget* dialogParent) : QObject(dialogParent), parent_(dialogParent) {}

QString RetrainCompare::weightsFileFor(const QString& dir) {
  const QFileInfo folder(QDir::cleanPath(dir));
  return folder.absolutePath() + QLatin1Char('/') + folder.fileName() + QStringLiteral("_part_affordance_") +
         QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")) + QStringLiteral(".pt");
}

AffordanceTrainingDialog* RetrainCompare::open(const QString& dir) {
  if (!training_) {
    training_ = new AffordanceTrainingDialog(parent_);
    connect(training_, &AffordanceTrainingDialog::trained, this, [this](const QString& file) { compare(file); });
  }
  if (!training_->job()->running()) {
    TrainingRequest r = training_->request(); // the epochs and the rest as last chosen
    r.dataDir = dir;
    r.wholeObject = false;
    r.weightsFile = weightsFileFor(dir);
    training_->setRequest(r);
  }
  training_->show();
  training_->raise();
  return training_;
}

AffordanceComparisonDialog* RetrainCompare::compare(const QString& retrained) {
  if (!comparison_) {
    comparison_ = new AffordanceComparisonDialog(parent_);
    connect(comparison_, &AffordanceComparisonDialog::useForNextEpisode, this, &RetrainCompare::weightsChosen);
  }
  comparison_->setWeights(QSettings().value(settings::kAffordanceWeights).toString(), retrained);
  comparison_->show();
  comparison_->raise();
  if (!comparison_->heldOutDir().isEmpty()) comparison_->compare();
  return comparison_;
}

} // namespace adarpg::widgets
