#pragma once
/// What every `adarpg` command does with its arguments before its own work.
#include <QCommandLineParser>
#include <QStringList>

#include "sim/ObjectFiles.h"
#include "core/episode/BackendFactory.h"

#include <iostream>
#include <optional>

namespace adarpg::cli {

/// A usage error: the message on stderr, exit status 2.
inline int usageError(const QString& message) {
  std::cerr << "adarpg: " << message.toStdString() << "\n";
  return 2;
}

/// Parses `args` with `p` (which gets --help). Returns the exit status when the command is
/// already done (a usage error, or help printed), nothing when it should go on.
inline std::optional<int> parseCommand(QCommandLineParser& p, const QStringList& args) {
  p.addHelpOption();
  if (!p.parse(args)) return usageError(p.errorText());
  if (p.isSet("help")) {
    std::cout << p.helpText().toStdString();
    return 0;
  }
  return std::nullopt;
}

/// Reads --seed; false when it is not a non-negative integer.
inline bool readSeed(const QCommandLineParser& p, std::uint64_t& seed) {
  bool ok = false;
  seed = p.value("seed").toULongLong(&ok);
  return ok;
}

/// With --object FILE, `task` becomes that file's task (the file is built once, so a bad one
/// is named before any work). A usage error message when `taskOption` was given as well and
/// names another task. Throws adarpg::Error for a file that is refused.
inline std::optional<QString> readObjectTask(const QCommandLineParser& p, const QString& taskOption, std::string& task) {
  if (!p.isSet("object")) return std::nullopt;
  const std::string fileTask = sim::inspectObjectFile(p.value("object").toStdString(), 0).task;
  if (p.isSet(taskOption) && p.value(taskOption).toStdString() != fileTask)
    return QString("--object builds task '%1'; leave --%2 out or give that")
        .arg(QString::fromStdString(fileTask), taskOption);
  task = fileTask;
  return std::nullopt;
}

/// The options of grounder "http" (its token comes from $ADARPG_GROUNDER_TOKEN only).
inline void addGrounderServerOptions(QCommandLineParser& p) {
  p.addOptions({{"grounder-url", "Grounded-SAM server of --grounder http (default $ADARPG_GROUNDER_URL).", "URL"},
                {"grounder-timeout", "Seconds per segmentation request attempt.", "S", "30"},
                {"grounder-retries", "Retries after a server error, timeout or lost connection.", "N", "2"}});
}

/// Reads those options into `c`; a usage error message when one is not a number.
inline std::optional<QString> readGrounderServerOptions(const QCommandLineParser& p, GrounderServerChoice& c) {
  bool okT = false, okR = false;
  c.url = p.value("grounder-url").toStdString();
  c.timeoutS = p.value("grounder-timeout").toDouble(&okT);
  c.maxRetries = p.value("grounder-retries").toInt(&okR);
  if (!okT || !(c.timeoutS > 0)) return QString("--grounder-timeout must be a positive number of seconds");
  if (!okR || c.maxRetries < 0) return QString("--grounder-retries must be a non-negative integer");
  return std::nullopt;
}

/// The model files and thresholds of grounder "torchscript" (each path defaults to the
/// environment variable named in its help).
inline void addTorchScriptOptions(QCommandLineParser& p) {
  p.addOptions(
      {{"sam-encoder", "SAM image encoder TorchScript file of --grounder torchscript ($ADARPG_SAM_ENCODER).", "FILE"},
       {"sam-decoder", "SAM prompt decoder TorchScript file ($ADARPG_SAM_DECODER).", "FILE"},
       {"grounding-dino", "GroundingDINO TorchScript file ($ADARPG_GROUNDING_DINO).", "FILE"},
       {"bert-vocab", "BERT-base-uncased vocab.txt of GroundingDINO ($ADARPG_BERT_VOCAB).", "FILE"},
       {"box-threshold", "GroundingDINO box threshold.", "P", "0.35"},
       {"text-threshold", "GroundingDINO text threshold.", "P", "0.25"},
       {"torch-threads", "libtorch intra-op threads of the TorchScript models (0: unchanged).", "N", "0"}});
}

/// Reads those options into `c`; a usage error message when one is malformed.
inline std::optional<QString> readTorchScriptOptions(const QCommandLineParser& p, TorchScriptChoice& c) {
  bool okB = false, okT = false, okN = false;
  c.samEncoder = p.value("sam-encoder").toStdString();
  c.samDecoder = p.value("sam-decoder").toStdString();
  c.groundingDino = p.value("grounding-dino").toStdString();
  c.bertVocab = p.value("bert-vocab").toStdString();
  c.boxThreshold = p.value("box-threshold").toDouble(&okB);
  c.textThreshold = p.value("text-threshold").toDouble(&okT);
  c.threads = p.value("torch-threads").toInt(&okN);
  if (!okB || !okT || !(c.boxThreshold >= 0 && c.boxThreshold < 1) || !(c.textThreshold >= 0 && c.textThreshold < 1))
    return QString("--box-threshold and --text-threshold must be numbers in [0, 1)");
  if (!okN || c.threads < 0) return QString("--torch-threads must be a non-negative integer");
  return std::nullopt;
}

} // namespace adarpg::cli
