#include "app/ObjectCommand.h"
#include "app/CommandLine.h"

#include "sim/ObjectFiles.h"
#include "core/common/Error.h"

#include <QCommandLineParser>
#include <nlohmann/json.hpp>

#include <iostream>

namespace adarpg::cli {

int runObjectCheck(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Build an object file and show its parts and joints, or name the field that is wrong.");
  p.addPositionalArgument("file", "Object file (resources/objects/*.json, or a sidecar naming a URDF).");
  p.addOptions({{"seed", "Seed to build it for.", "S", "0"}, {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  if (p.positionalArguments().size() != 1) return usageError("give one object file");
  std::uint64_t seed = 0;
  if (!readSeed(p, seed)) return usageError("--seed must be a non-negative integer");
  const std::string file = p.positionalArguments().front().toStdString();
  try {
    const sim::ObjectSummary object = sim::inspectObjectFile(file, seed);
    nlohmann::json parts = nlohmann::json::array();
    for (const auto& part : object.parts)
      parts.push_back({{"link", part.link},
                       {"kind", part.kind},
                       {"surface", part.surface},
                       {"size_m", {part.size.x(), part.size.y(), part.size.z()}}});
    const nlohmann::json out = {{"file", file},
                                {"seed", seed},
                                {"task", object.task},
                                {"instruction", object.instruction},
                                {"parts", parts},
                                {"mechanism", object.mechanism},
                                {"success_at_rest", object.successAtRest}};
    if (p.isSet("json")) {
      std::cout << out.dump() << std::endl;
    } else {
      std::cout << file << ": task " << object.task << " (\"" << object.instruction << "\"), seed " << seed << "\n";
      for (const auto& part : object.parts)
        std::cout << "  part " << part.link << ": " << part.kind << ", surface " << part.surface << ", size "
                  << part.size.x() << " x " << part.size.y() << " x " << part.size.z() << " m\n";
      std::cout << "  " << object.mechanism << "\n";
    }
    if (object.successAtRest) {
      std::cerr << "adarpg: object: " << file << ": success: the check holds before anything moved\n";
      return 2;
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

int runObjectExport(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      "Write a task's object for one seed as a PartNet-Mobility-style folder: mobility.urdf, "
      "textured_objs/*.obj and the adarpg.json sidecar (load it with --object DIR/adarpg.json).");
  p.addOptions({{"task", "Task name.", "T", "bottle"},
                {"seed", "Seed whose shapes are written.", "S", "0"},
                {"out", "Output folder.", "DIR"},
                {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  std::uint64_t seed = 0;
  if (!readSeed(p, seed)) return usageError("--seed must be a non-negative integer");
  if (!p.isSet("out")) return usageError("--out DIR is required");
  const std::string task = p.value("task").toStdString(), out = p.value("out").toStdString();
  try {
    const std::string sidecar = sim::exportTaskObject(task, seed, out);
    if (p.isSet("json"))
      std::cout << nlohmann::json{{"task", task}, {"seed", seed}, {"folder", out}, {"sidecar", sidecar}}.dump()
                << std::endl;
    else
      std::cout << "wrote " << task << " seed " << seed << " to " << out << " (sidecar " << sidecar << ")\n";
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
