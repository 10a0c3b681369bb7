#include "widgets/dialogs/SettingsDialog.h"

#include "widgets/dialogs/ChoiceCombo.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace adarpg::widgets {
namespace {

QDoubleSpinBox* spin(const QString& name, double lo, double hi, double step, int decimals, const QString& suffix,
                     QWidget* parent) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(name);
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  return s;
}

} // namespace

SettingsDialog::SettingsDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("settingsDialog"));
  setWindowTitle(tr("Settings"));

  auto* backends = new QGroupBox(tr("Backends"), this);
  auto* bf = new QFormLayout(backends);
  reasoner_ = choiceCombo(QStringLiteral("reasonerCombo"), reasonerNames(), backends);
  grounder_ = choiceCombo(QStringLiteral("grounderCombo"), grounderNames(), backends);
  QWidget* row = nullptr;
  python_ = pathField(QStringLiteral("pythonEdit"), false, backends, &row);
  python_->setPlaceholderText(tr("python3 on PATH"));
  bf->addRow(tr("Reasoner"), reasoner_);
  bf->addRow(tr("Grounder and segmenter"), grounder_);
  bf->addRow(tr("Policy sandbox interpreter"), row);
  variant_ = choiceCombo(QStringLiteral("variantCombo"), variantNames(), backends);
  variant_->setToolTip(tr("full and no-prompt score the part with the affordance model; no-affordance grasps "
                          "the part's centre"));
  bf->addRow(tr("Variant"), variant_);
  grounderUrl_ = new QLineEdit(backends);
  grounderUrl_->setObjectName(QStringLiteral("grounderUrlEdit"));
  grounderUrl_->setPlaceholderText(tr("$ADARPG_GROUNDER_URL"));
  bf->addRow(tr("Grounded-SAM server (grounder http)"), grounderUrl_);
  robotUrl_ = new QLineEdit(backends);
  robotUrl_->setObjectName(QStringLiteral("robotUrlEdit"));
  robotUrl_->setPlaceholderText(tr("the simulator in process"));
  robotUrl_->setToolTip(tr("A robot bridge server, tcp://HOST:PORT (as adarpg episode --robot): new episodes run "
                           "on it, each one's first motion waits for Confirm motion"));
  bf->addRow(tr("Robot (tcp://HOST:PORT)"), robotUrl_);

  auto* models = new QGroupBox(tr("Model files (grounder torchscript; variants full and no-prompt)"), this);
  auto* mf = new QFormLayout(models);
  samEncoder_ = pathField(QStringLiteral("samEncoderEdit"), false, models, &row);
  samEncoder_->setPlaceholderText(QStringLiteral("$ADARPG_SAM_ENCODER"));
  mf->addRow(tr("SAM encoder"), row);
  samDecoder_ = pathField(QStringLiteral("samDecoderEdit"), false, models, &row);
  samDecoder_->setPlaceholderText(QStringLiteral("$ADARPG_SAM_DECODER"));
  mf->addRow(tr("SAM decoder"), row);
  groundingDino_ = pathField(QStringLiteral("groundingDinoEdit"), false, models, &row);
  groundingDino_->setPlaceholderText(QStringLiteral("$ADARPG_GROUNDING_DINO"));
  mf->addRow(tr("GroundingDINO"), row);
  bertVocab_ = pathField(QStringLiteral("bertVocabEdit"), false, models, &row);
  bertVocab_->setPlaceholderText(QStringLiteral("$ADARPG_BERT_VOCAB"));
  mf->addRow(tr("BERT vocabulary"), row);
  boxThreshold_ = spin(QStringLiteral("boxThresholdSpin"), 0, 1, 0.05, 2, QString(), models);
  textThreshold_ = spin(QStringLiteral("textThresholdSpin"), 0, 1, 0.05, 2, QString(), models);
  mf->addRow(tr("Box threshold"), boxThreshold_);
  mf->addRow(tr("Text threshold"), textThreshold_);
  affordanceWeights_ = pathField(QStringLiteral("affordanceWeightsEdit"), false, models, &row);
  affordanceWeights_->setPlaceholderText(tr("the embedded weights"));
  mf->addRow(tr("Part affordance weights"), row);

  auto* llm = new QGroupBox(tr("Language model (reasoner openai)"), this);
  auto* lf = new QFormLayout(llm);
  baseUrl_ = new QLineEdit(llm);
  baseUrl_->setObjectName(QStringLiteral("baseUrlEdit"));
  baseUrl_->setPlaceholderText(tr("$OPENAI_BASE_URL, else https://api.openai.com/v1"));
  model_ = new QLineEdit(llm);
  model_->setObjectName(QStringLiteral("modelEdit"));
  timeout_ = spin(QStringLiteral("timeoutSpin"), 1, 3600, 10, 0, tr(" s"), llm);
  mode_ = choiceCombo(QStringLiteral("modeCombo"), {"live", "record", "replay"}, llm);
  store_ = pathField(QStringLiteral("storeEdit"), true, llm, &row);
  lf->addRow(tr("Endpoint"), baseUrl_);
  lf->addRow(tr("Model"), model_);
  lf->addRow(tr("Timeout per attempt"), timeout_);
  lf->addRow(tr("Replies"), mode_);
  lf->addRow(tr("Reply store folder"), row);
  prompts_ = pathField(QStringLiteral("promptsEdit"), true, llm, &row);
  prompts_->setPlaceholderText(tr("the embedded prompts"));
  lf->addRow(tr("Prompt folder"), row);
  keyStatus_ = new QLabel(apiKeyStatus(), llm);
  keyStatus_->setObjectName(QStringLiteral("apiKeyStatus"));
  keyStatus_->setWordWrap(true);
  lf->addRow(tr("API key"), keyStatus_);

  auto* skills = new QGroupBox(tr("Skills"), this);
  auto* sf = new QFormLayout(skills);
  threshold_ = spin(QStringLiteral("thresholdSpin"), 0, 1, 0.05, 2, QString(), skills);
  successFraction_ = spin(QStringLiteral("successFractionSpin"), 0.05, 1, 0.05, 2, QString(), skills);
  translationStep_ = spin(QStringLiteral("translationStepSpin"), 0.1, 20, 0.5, 1, tr(" cm"), skills);
  rotationStep_ = spin(QStringLiteral("rotationStepSpin"), 1, 90, 5, 0, tr("°"), skills);
  sf->addRow(tr("Affordance score threshold"), threshold_);
  sf->addRow(tr("Fraction of a step that counts as success"), successFraction_);
  sf->addRow(tr("Push, pull and move step"), translationStep_);
  sf->addRow(tr("Rotation step"), rotationStep_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  // Two columns: the dialog has more rows than fit a laptop screen's height in one.
  auto* columns = new QHBoxLayout;
  auto* left = new QVBoxLayout;
  left->addWidget(backends);
  left->addWidget(models);
  left->addStretch(1);
  auto* right = new QVBoxLayout;
  right->addWidget(llm);
  right->addWidget(skills);
  right->addStretch(1);
  columns->addLayout(left);
  columns->addLayout(right);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(columns);
  layout->addWidget(new QLabel(tr("New episodes use these settings; the open one keeps its own."), this));
  layout->addWidget(buttons);
  setValues({}, {});
}

QLineEdit* SettingsDialog::pathField(const QString& objectName, bool directory, QWidget* parent, QWidget** row) {
  *row = new QWidget(parent);
  auto* h = new QHBoxLayout(*row);
  h->setContentsMargins(0, 0, 0, 0);
  auto* edit = new QLineEdit(*row);
  edit->setObjectName(objectName);
  auto* browse = new QToolButton(*row);
  browse->setText(QStringLiteral("…"));
  connect(browse, &QToolButton::clicked, this, [this, edit, directory] {
    const QString path = directory ? QFileDialog::getExistingDirectory(this, QString(), edit->text())
                                   : QFileDialog::getOpenFileName(this, QString(), edit->text());
    if (!path.isEmpty()) edit->setText(path);
  });
  h->addWidget(edit, 1);
  h->addWidget(browse);
  return edit;
}

QString SettingsDialog::apiKeyStatus() const {
  // Only whether it is set: the key itself is never shown, stored or logged.
  return qEnvironmentVariableIsEmpty("OPENAI_API_KEY")
             ? tr("OPENAI_API_KEY is not set in the environment (needed for remote servers only)")
             : tr("OPENAI_API_KEY is set in the environment; it is never stored");
}

void SettingsDialog::setValues(const BackendChoice& c, const SkillParams& p) {
  selectChoice(reasoner_, c.reasoner);
  selectChoice(grounder_, c.grounder);
  python_->setText(QString::fromStdString(c.python));
  selectChoice(variant_, toString(c.variant));
  grounderUrl_->setText(QString::fromStdString(c.server.url));
  samEncoder_->setText(QString::fromStdString(c.torchscript.samEncoder));
  samDecoder_->setText(QString::fromStdString(c.torchscript.samDecoder));
  groundingDino_->setText(QString::fromStdString(c.torchscript.groundingDino));
  bertVocab_->setText(QString::fromStdString(c.torchscript.bertVocab));
  boxThreshold_->setValue(c.torchscript.boxThreshold);
  textThreshold_->setValue(c.torchscript.textThreshold);
  affordanceWeights_->setText(QString::fromStdString(c.affordanceWeights));
  baseUrl_->setText(QString::fromStdString(c.llm.baseUrl));
  model_->setText(QString::fromStdString(c.llm.model));
  timeout_->setValue(c.llm.timeoutS);
  selectChoice(mode_, c.llm.mode);
  store_->setText(QString::fromStdString(c.llm.storeDir));
  prompts_->setText(QString::fromStdString(c.llm.promptDir));
  threshold_->setValue(p.scoreThreshold);
  successFraction_->setValue(p.successFraction);
  translationStep_->setValue(p.translationStep * 100);
  rotationStep_->setValue(p.rotationStep * 180 / M_PI);
}

void SettingsDialog::setRobotUrl(const QString& url) { robotUrl_->setText(url); }

QString SettingsDialog::robotUrl() const { return robotUrl_->text().trimmed(); }

BackendChoice SettingsDialog::choice() const {
  BackendChoice c;
  c.reasoner = reasoner_->currentText().toStdString();
  c.grounder = grounder_->currentText().toStdString();
  c.python = python_->text().trimmed().toStdString();
  c.variant = parseVariant(variant_->currentText().toStdString()); // the combo lists only valid names
  c.server.url = grounderUrl_->text().trimmed().toStdString();
  c.torchscript.samEncoder = samEncoder_->text().trimmed().toStdString();
  c.torchscript.samDecoder = samDecoder_->text().trimmed().toStdString();
  c.torchscript.groundingDino = groundingDino_->text().trimmed().toStdString();
  c.torchscript.bertVocab = bertVocab_->text().trimmed().toStdString();
  c.torchscript.boxThreshold = boxThreshold_->value();
  c.torchscript.textThreshold = textThreshold_->value();
  c.affordanceWeights = affordanceWeights_->text().trimmed().toStdString();
  c.llm.baseUrl = baseUrl_->text().trimmed().toStdString();
  c.llm.model = model_->text().trimmed().toStdString();
  c.llm.timeoutS = timeout_->value();
  c.llm.mode = mode_->currentText().toStdString();
  c.llm.storeDir = store_->text().trimmed().toStdString();
  c.llm.promptDir = prompts_->text().trimmed().toStdString();
  return c;
}

SkillParams SettingsDialog::params(SkillParams p) const {
  p.scoreThreshold = threshold_->value();
  p.successFraction = successFraction_->value();
  p.translationStep = translationStep_->value() / 100;
  p.rotationStep = rotationStep_->value() * M_PI / 180;
  return p;
}

} // namespace adarpg::widgets
