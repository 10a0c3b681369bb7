#include "widgets/session/ConsoleSettings.h"

#include "widgets/session/SettingsKeys.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QSettings>

#include <cmath>

namespace adarpg::widgets {
namespace {

std::string str(const QSettings& s, const char* key, const std::string& fallback) {
  return s.contains(key) ? s.value(key).toString().toStdString() : fallback;
}

double num(const QSettings& s, const char* key, double fallback) {
  bool ok = false;
  const double v = s.value(key).toDouble(&ok);
  return s.contains(key) && ok && std::isfinite(v) ? v : fallback;
}

} // namespace

BackendChoice backendChoiceFrom(const QSettings& s) {
  BackendChoice c;
  c.reasoner = str(s, settings::kReasoner, c.reasoner);
  c.grounder = str(s, settings::kGrounder, c.grounder);
  c.python = str(s, settings::kPython, c.python);
  try {
    c.variant = parseVariant(str(s, settings::kVariant, toString(c.variant)));
  } catch (const std::exception&) {
    // An unknown stored variant (an older or newer build) keeps the default.
  }
  c.server.url = str(s, settings::kGrounderUrl, c.server.url);
  c.torchscript.samEncoder = str(s, settings::kSamEncoder, c.torchscript.samEncoder);
  c.torchscript.samDecoder = str(s, settings::kSamDecoder, c.torchscript.samDecoder);
  c.torchscript.groundingDino = str(s, settings::kGroundingDino, c.torchscript.groundingDino);
  c.torchscript.bertVocab = str(s, settings::kBertVocab, c.torchscript.bertVocab);
  c.torchscript.boxThreshold = num(s, settings::kBoxThreshold, c.torchscript.boxThreshold);
  c.torchscript.textThreshold = num(s, settings::kTextThreshold, c.torchscript.textThreshold);
  c.affordanceWeights = str(s, settings::kAffordanceWeights, c.affordanceWeights);
  c.llm.baseUrl = str(s, settings::kLlmBaseUrl, c.llm.baseUrl);
  c.llm.model = str(s, settings::kLlmModel, c.llm.model);
  c.llm.timeoutS = num(s, settings::kLlmTimeoutS, c.llm.timeoutS);
  c.llm.mode = str(s, settings::kLlmMode, c.llm.mode);
  c.llm.storeDir = str(s, settings::kLlmStoreDir, c.llm.storeDir);
  c.llm.promptDir = str(s, settings::kLlmPromptDir, c.llm.promptDir);
  return c;
}

SkillParams skillParamsFrom(const QSettings& s, SkillParams p) {
  p.scoreThreshold = num(s, settings::kScoreThreshold, p.scoreThreshold);
  p.successFraction = num(s, settings::kSuccessFraction, p.successFraction);
  p.translationStep = num(s, settings::kTranslationStepM, p.translationStep);
  p.rotationStep = num(s, settings::kRotationStepDeg, p.rotationStep * 180 / M_PI) * M_PI / 180;
  return p;
}

void store(QSettings& s, const BackendChoice& c, const SkillParams& p) {
  const auto q = [](const std::string& v) { return QString::fromStdString(v); };
  s.setValue(settings::kReasoner, q(c.reasoner));
  s.setValue(settings::kGrounder, q(c.grounder));
  s.setValue(settings::kPython, q(c.python));
  s.setValue(settings::kVariant, QString::fromUtf8(toString(c.variant)));
  s.setValue(settings::kGrounderUrl, q(c.server.url));
  s.setValue(settings::kSamEncoder, q(c.torchscript.samEncoder));
  s.setValue(settings::kSamDecoder, q(c.torchscript.samDecoder));
  s.setValue(settings::kGroundingDino, q(c.torchscript.groundingDino));
  s.setValue(settings::kBertVocab, q(c.torchscript.bertVocab));
  s.setValue(settings::kBoxThreshold, c.torchscript.boxThreshold);
  s.setValue(settings::kTextThreshold, c.torchscript.textThreshold);
  s.setValue(settings::kAffordanceWeights, q(c.affordanceWeights));
  s.setValue(settings::kLlmBaseUrl, q(c.llm.baseUrl));
  s.setValue(settings::kLlmModel, q(c.llm.model));
  s.setValue(settings::kLlmTimeoutS, c.llm.timeoutS);
  s.setValue(settings::kLlmMode, q(c.llm.mode));
  s.setValue(settings::kLlmStoreDir, q(c.llm.storeDir));
  s.setValue(settings::kLlmPromptDir, q(c.llm.promptDir));
  s.setValue(settings::kScoreThreshold, p.scoreThreshold);
  s.setValue(settings::kSuccessFraction, p.successFraction);
  s.setValue(settings::kTranslationStepM, p.translationStep);
  s.setValue(settings::kRotationStepDeg, p.rotationStep * 180 / M_PI);
}

QStringList unreadableModelFiles(const BackendChoice& c) {
  const std::pair<const char*, const std::string*> files[] = {
      {QT_TRANSLATE_NOOP("adarpg::widgets::SettingsDialog", "SAM encoder"), &c.torchscript.samEncoder},
      {QT_TRANSLATE_NOOP("adarpg::widgets::SettingsDialog", "SAM decoder"), &c.torchscript.samDecoder},
      {QT_TRANSLATE_NOOP("adarpg::widgets::SettingsDialog", "GroundingDINO"), &c.torchscript.groundingDino},
      {QT_TRANSLATE_NOOP("adarpg::widgets::SettingsDialog", "BERT vocabulary"), &c.torchscript.bertVocab},
      {QT_TRANSLATE_NOOP("adarpg::widgets::SettingsDialog", "Part affordance weights"), &c.affordanceWeights},
  };
  QStringList problems;
  for (const auto& [what, path] : files) {
    if (path->empty()) continue; // the environment variable or the embedded file
    const QString p = QString::fromStdString(*path);
    const QFileInfo info(p);
    const QString name = QCoreApplication::translate("adarpg::widgets::SettingsDialog", what);
    if (!info.exists())
      problems
          << QCoreApplication::translate("adarpg::widgets::SettingsDialog", "%1 file %2 does not exist").arg(name, p);
    else if (!info.isFile() || !info.isReadable())
      problems << QCoreApplication::translate("adarpg::widgets::SettingsDialog", "%1 file %2 is not a readable file")
                      .arg(name, p);
  }
  return problems;
}

} // namespace adarpg::widgets
