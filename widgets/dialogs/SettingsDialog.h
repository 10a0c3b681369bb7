#pragma once
/// The settings dialog: backends and variant, the language model's endpoint and files, the
/// model files of the TorchScript perception and the part affordance weights, skill thresholds
/// and step sizes. It edits values only; SettingsReaction stores and applies them. There is
/// no field for the API key: it is read from OPENAI_API_KEY, and the dialog says whether
/// that is set.
#include "core/episode/BackendFactory.h"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace adarpg::widgets {

class SettingsDialog : public QDialog {
  Q_OBJECT
public:
  explicit SettingsDialog(QWidget* parent = nullptr);

  void setValues(const BackendChoice& choice, const SkillParams& params);
  BackendChoice choice() const;
  /// `base` with the dialog's thresholds and step sizes.
  SkillParams params(SkillParams base) const;
  /// The robot URL field: empty (the simulator in process) or tcp://HOST:PORT.
  void setRobotUrl(const QString& url);
  QString robotUrl() const;
  /// "OPENAI_API_KEY is set ..." or "... is not set ...", as shown.
  QString apiKeyStatus() const;

private:
  QLineEdit* pathField(const QString& objectName, bool directory, QWidget* parent, QWidget** row);

  QComboBox* reasoner_ = nullptr;
  QComboBox* grounder_ = nullptr;
  QComboBox* variant_ = nullptr;
  QLineEdit* grounderUrl_ = nullptr;
  QLineEdit* robotUrl_ = nullptr;
  QLineEdit* python_ = nullptr;
  QLineEdit* samEncoder_ = nullptr;
  QLineEdit* samDecoder_ = nullptr;
  QLineEdit* groundingDino_ = nullptr;
  QLineEdit* bertVocab_ = nullptr;
  QDoubleSpinBox* boxThreshold_ = nullptr;
  QDoubleSpinBox* textThreshold_ = nullptr;
  QLineEdit* affordanceWeights_ = nullptr;
  QLineEdit* baseUrl_ = nullptr;
  QLineEdit* model_ = nullptr;
  QDoubleSpinBox* timeout_ = nullptr;
  QComboBox* mode_ = nullptr;
  QLineEdit* store_ = nullptr;
  QLineEdit* prompts_ = nullptr;
  QLabel* keyStatus_ = nullptr;
  QDoubleSpinBox* threshold_ = nullptr;
  QDoubleSpinBox* successFraction_ = nullptr;
  QDoubleSpinBox* translationStep_ = nullptr;
  QDoubleSpinBox* rotationStep_ = nullptr;
};

} // namespace adarpg::widgets
