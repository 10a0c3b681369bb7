#pragma once
/// `adarpg bench --objects DIR`: every object file in a folder, one row per object, the full
/// method and the no-affordance variant side by side, and which of its parts the affordance
/// model never saw the like of in training (a part category or kind outside the part library).
#include "core/episode/BenchWorkers.h"

#include <QString>
#include <QStringList>
#include <string>
#include <vector>

namespace adarpg::cli {

/// The object files of `dir`: DIR/*/adarpg.json and DIR/*.json, sorted by path. Throws a
/// config Error naming the folder when it is not one or holds no object file.
QStringList objectFilesIn(const QString& dir);
/// An object file's row name: its folder's name for DIR/NAME/adarpg.json, else its base name.
std::string objectRowName(const QString& file);

/// Whether the part library trains on a category (an object file's task, '_' read as a
/// space, case ignored) and on a part kind (handle, knob, ...: a word of a library part's kind).
bool categoryInTraining(const std::string& task);
bool kindInTraining(const std::string& kind);

struct ObjectBenchOptions {
  QString dir;
  int episodes = 5; ///< seeds 0..episodes-1 per object and variant
  std::vector<std::string> variants = {"full", "no-affordance"};
  WorkerPoolOptions pool; ///< program, common worker arguments, workers, timeout
  std::string reasoner, grounder;
  bool json = false;
  QString out; ///< also write the JSON result here when not empty
};

/// Runs the benchmark, prints the table (or JSON) and returns the exit status.
int runObjectBench(const ObjectBenchOptions& options);

} // namespace adarpg::cli
