#pragma once
/// Episode > New episode with backends… : the task, the seed, the reasoner, the grounder and
/// the variant of the next episode in one dialog (the rest of the backends' settings, endpoints
/// and model files, stay in Settings).
#include "core/episode/BackendFactory.h"

#include <QDialog>

class QComboBox;
class QSpinBox;

namespace adarpg::widgets {

class NewEpisodeDialog : public QDialog {
  Q_OBJECT
public:
  NewEpisodeDialog(const QStringList& tasks, QWidget* parent = nullptr);

  void setValues(const QString& task, quint64 seed, const BackendChoice& choice);
  QString task() const;
  quint64 seed() const;
  /// `base` with this dialog's reasoner, grounder and variant.
  BackendChoice choice(BackendChoice base) const;

private:
  QComboBox* task_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QComboBox* reasoner_ = nullptr;
  QComboBox* grounder_ = nullptr;
  QComboBox* variant_ = nullptr;
};

} // namespace adarpg::widgets
