#include "app/ObjectCommand.h"
#include "app/CommandLine.h"

#include "sim/ObjectFiles.h"
#include "core/common/Error.h"

#include <QCommandLineParser>
#include <nlohmann/json.hpp>

#include <QString>
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <iostream>

namespace adarpg::cli {
namespace {
// A part shown by fewer camera pixels is barely in view: the camera that frames it itself tries
// other places below this count (docs/objects.md).
constexpr int kFewPixels = 100;

// A raise (m) rounded up to the centimetre, so that it clears what it is for.
double raiseFor(double depth) { return std::ceil(depth * 100 - 1e-6) / 100; }

nlohmann::json runsInto(const sim::ObjectSummary::Part& part) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : part.sweep)
    out.push_back({{"towards", c.to}, {"meets_at", c.meetsAt}, {"sinks_m", c.deepest}, {"sinks_halfway_m", c.halfway}});
  return out;
}

// Where a part's joint runs into the table, one line each way, with the raise that frees the
// first half of the way (a door need not open flat to be open; a larger raise may take the part
// out of the arm's reach), and the one that frees all of it.
std::string sweepLine(const sim::ObjectSummary::Part& part, const sim::SweepContact& c) {
  const auto num = [](double v) { return QString::number(v, 'f', 2).toStdString(); };
  const std::string all = num(raiseFor(c.deepest + sim::kMeetDepth)) + " m";
  const std::string raise = c.halfway > 0 ? num(raiseFor(c.halfway + sim::kMeetDepth)) +
                                                " m ('pose.xyz' z) to clear the first half of the "
                                                "way (" +
                                                all + " clears all of it)"
                                          : all + " ('pose.xyz' z) if it must go that far: its first half is clear";
  return part.joint + " (" + num(part.lower) + " to " + num(part.upper) + ", from " + num(part.start) +
         "): meets the table at " + num(c.meetsAt) + " on the way to " + num(c.to) + "; raise the object by " + raise;
}
} // namespace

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
    auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
    nlohmann::json parts = nlohmann::json::array();
    for (const auto& part : object.parts)
      parts.push_back({{"link", part.link},
                       {"kind", part.kind},
                       {"surface", part.surface},
                       {"size_m", vec(part.size)},
                       {"surface_centre", vec(part.surfaceCentre)},
                       {"surface_normal", vec(part.surfaceNormal)},
                       {"pixels", part.pixels},
                       {"in_view", part.pixels > 0},
                       {"reachable", part.reachable},
                       {"reached_tilted", part.reachedTilted},
                       {"reachable_if_moved", vec(part.reachableIfMoved)},
                       {"hand_clearance_m", part.handClearance},
                       {"joint", part.joint},
                       {"range", {part.lower, part.upper}},
                       {"start", part.start},
                       {"meets_table", runsInto(part)}});
    nlohmann::json masses = nlohmann::json::object();
    for (const auto& [link, kg] : object.masses) masses[link] = kg;
    const nlohmann::json out = {
        {"file", file},
        {"seed", seed},
        {"task", object.task},
        {"instruction", object.instruction},
        {"parts", parts},
        {"world_bounds", {{"min", vec(object.worldBounds.min())}, {"max", vec(object.worldBounds.max())}}},
        {"stands_up_m", object.standsUp},
        {"masses_kg", masses},
        {"mechanism", object.mechanism},
        {"success_at_rest", object.successAtRest},
        {"warnings", object.warnings}};
    if (p.isSet("json")) {
      std::cout << out.dump() << std::endl;
    } else {
      const auto& b = object.worldBounds;
      std::printf("%s: task %s (\"%s\"), seed %llu\n", file.c_str(), object.task.c_str(), object.instruction.c_str(),
                  static_cast<unsigned long long>(seed));
      std::printf("  stands in x %.3f..%.3f, y %.3f..%.3f, z %.3f..%.3f m (the arm's base is at the origin)\n",
                  b.min().x(), b.max().x(), b.min().y(), b.max().y(), b.min().z(), b.max().z());
      if (object.standsUp > 0)
        std::printf("  stands %.1f mm off the table, so that the links that move clear it (they reach as low as "
                    "the rest, and would drag on it)\n",
                    1000 * object.standsUp);
      std::string massLine;
      for (const auto& [link, kg] : object.masses)
        massLine += " " + link + "=" + QString::number(kg, 'g', 3).toStdString();
      std::printf("  masses (kg):%s\n", massLine.c_str());
      for (const auto& part : object.parts) {
        std::printf("  part %s: %s, surface %s, size %.3f x %.3f x %.3f m, surface centre (%.3f, %.3f, %.3f) facing "
                    "(%.2f, %.2f, %.2f)\n",
                    part.link.c_str(), part.kind.c_str(), part.surface.c_str(), part.size.x(), part.size.y(),
                    part.size.z(), part.surfaceCentre.x(), part.surfaceCentre.y(), part.surfaceCentre.z(),
                    part.surfaceNormal.x(), part.surfaceNormal.y(), part.surfaceNormal.z());
        const Eigen::Vector3d& m = part.reachableIfMoved;
        const std::string
            reach = part.reachable ? (part.reachedTilted ? "reachable from the arm, approached tilted from its normal"
                                                         : "reachable from the arm")
                    : m.isZero()
                        ? "NOT reachable against its surface, nor with the object moved up to 15 cm along x or "
                          "20 cm up: check 'pose.xyz' and 'surface'"
                        : "NOT reachable against its surface; it would be with the object moved by (" +
                              QString::number(m.x(), 'f', 2).toStdString() + ", " +
                              QString::number(m.z(), 'f', 2).toStdString() +
                              ") m in x and z ('pose.xyz'; x away from the arm's base, z up)";
        const std::string view = part.pixels >= kFewPixels ? "in view (" + std::to_string(part.pixels) + " pixels)"
                                 : part.pixels > 0         ? "barely in view (" + std::to_string(part.pixels) +
                                                         " pixels): set 'look_at' / 'camera', or check 'pose'"
                                                   : "NOT in view: set 'look_at' / 'camera', or check 'pose'";
        std::printf("    %s; %s\n", view.c_str(), reach.c_str());
        if (part.handClearance < 0) // a centimetre's margin over the table, in whole centimetres
          std::printf("    the hand (20 cm along its fingers' closing axis) would meet the table %.0f mm deep at a "
                      "straight grasp: raise the object %d cm ('pose.xyz' z)\n",
                      -1000 * part.handClearance, int(std::ceil(100 * (0.01 - part.handClearance))));
        for (const auto& c : part.sweep) std::printf("    %s\n", sweepLine(part, c).c_str());
      }
      std::printf("  %s\n", object.mechanism.c_str());
      const std::size_t shown = std::min<std::size_t>(object.warnings.size(), 10);
      for (std::size_t k = 0; k < shown; ++k) std::printf("  warning: %s\n", object.warnings[k].c_str());
      if (object.warnings.size() > shown)
        std::printf("  ... and %zu more warnings (--json lists them all)\n", object.warnings.size() - shown);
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
