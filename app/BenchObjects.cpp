#include "app/BenchObjects.h"

#include "sim/ObjectFiles.h"
#include "core/affordance/PartShapes.h"
#include "core/common/Error.h"
#include "core/episode/ContentHashes.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSaveFile>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>

namespace adarpg::cli {
namespace {

std::string lowerWords(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += c == '_' ? ' ' : static_cast<char>(std::tolower(c));
  return out;
}

/// One object of the folder: what its file declares, or why it was refused.
struct ObjectRow {
  QString file;
  std::string name, task, error;
  std::vector<sim::ObjectSummary::Part> parts;
  std::map<std::string, std::vector<BenchOutcome>> byVariant;
};

} // namespace

std::string objectRowName(const QString& file) {
  const QFileInfo f(file);
  return (f.fileName() == "adarpg.json" ? f.dir().dirName() : f.completeBaseName()).toStdString();
}

QStringList objectFilesIn(const QString& dir) {
  if (!QFileInfo(dir).isDir()) throw Error("config", "--objects " + dir.toStdString() + " is not a folder");
  QStringList files;
  const QDir d(dir);
  for (const QString& sub : d.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name))
    if (QFileInfo(d.filePath(sub + "/adarpg.json")).isFile()) files << d.absoluteFilePath(sub + "/adarpg.json");
  for (const QString& f : d.entryList({"*.json"}, QDir::Files, QDir::Name)) files << d.absoluteFilePath(f);
  std::sort(files.begin(), files.end());
  if (files.isEmpty())
    throw Error("config", "no object file in " + dir.toStdString() + " (looked for */adarpg.json and *.json)");
  return files;
}

bool categoryInTraining(const std::string& task) {
  const std::string t = lowerWords(task);
  for (const auto& c : trainingCategories())
    if (lowerWords(c.category) == t) return true;
  return false;
}

bool kindInTraining(const std::string& kind) {
  static const std::set<std::string> words = [] {
    std::set<std::string> w;
    for (const auto& s : makePartShapes(1)) {
      std::string k = lowerWords(s.kind) + " ";
      for (std::size_t b = 0, e; (e = k.find(' ', b)) != std::string::npos; b = e + 1)
        if (e > b) w.insert(k.substr(b, e - b));
    }
    return w;
  }();
  return words.count(lowerWords(kind)) > 0;
}

int runObjectBench(const ObjectBenchOptions& o) {
  QStringList files;
  try {
    files = objectFilesIn(o.dir);
  } catch (const Error& e) {
    std::cerr << "adarpg: bench: " << e.what() << "\n";
    return 2;
  }
  std::vector<ObjectRow> rows;
  std::vector<BenchJob> jobs;
  std::vector<std::pair<std::size_t, std::string>> jobRow; // job -> (row, variant)
  for (const QString& file : files) {
    ObjectRow& r = rows.emplace_back();
    r.file = file;
    r.name = objectRowName(file);
    try {
      const sim::ObjectSummary s = sim::inspectObjectFile(file.toStdString(), 0);
      r.task = s.task;
      r.parts = s.parts;
    } catch (const Error& e) {
      r.error = e.what(); // named in its row; the other objects still run
      continue;
    }
    for (const auto& v : o.variants)
      for (int seed = 0; seed < o.episodes; ++seed) {
        BenchJob j;
        j.task = r.task;
        j.seed = std::uint64_t(seed);
        j.index = int(jobs.size());
        j.args = {"--object", file.toStdString(), "--variant", v};
        jobs.push_back(j);
        jobRow.push_back({rows.size() - 1, v});
      }
  }
  std::fprintf(stderr, "adarpg bench: %zu objects, %zu episodes on %d workers\n", rows.size(), jobs.size(),
               o.pool.workers);
  QElapsedTimer clock;
  clock.start();
  WorkerPoolResult pool = runWorkerPool(jobs, o.pool);
  for (const auto& e : pool.outcomes) {
    const auto& [row, variant] = jobRow[std::size_t(e.index)];
    rows[row].byVariant[variant].push_back(e);
  }
  addContentHashes(pool.backends);

  using nlohmann::json;
  json out;
  out["settings"] = {{"objects_dir", QFileInfo(o.dir).absoluteFilePath().toStdString()},
                     {"episodes", o.episodes},
                     {"variants", o.variants},
                     {"reasoner", o.reasoner},
                     {"grounder", o.grounder}};
  out["backends"] = pool.backends;
  if (o.reasoner == "offline")
    out["reasoner_note"] = "offline: the embedded stand-in for the language model (task policies for the nine "
                           "tasks, the general policy for others), not a model";
  out["wall_s"] = double(clock.nsecsElapsed()) / 1e9;
  out["cpu_s"] = pool.cpuS;
  json list = json::array();
  std::map<std::string, std::pair<int, int>> totals; // variant -> (successes, episodes)
  for (const auto& r : rows) {
    json j = {{"name", r.name}, {"file", r.file.toStdString()}, {"task", r.task}};
    if (!r.error.empty()) {
      j["error"] = r.error;
      list.push_back(j);
      continue;
    }
    j["category_in_training"] = categoryInTraining(r.task);
    json parts = json::array();
    for (const auto& p : r.parts)
      parts.push_back({{"link", p.link},
                       {"kind", p.kind},
                       {"kind_in_training", kindInTraining(p.kind)},
                       {"novel", !categoryInTraining(r.task) || !kindInTraining(p.kind)}});
    j["parts"] = parts;
    std::set<std::string> policies;
    json variants = json::object();
    for (const auto& [v, eps] : r.byVariant) {
      int ok = 0;
      std::map<std::string, int> failures;
      for (const auto& e : eps) {
        ok += e.success;
        if (!e.success) ++failures[e.reason];
        if (!e.policy.empty()) policies.insert(e.policy);
      }
      variants[v] = {{"episodes", eps.size()},
                     {"successes", ok},
                     {"rate", eps.empty() ? 0.0 : double(ok) / eps.size()},
                     {"failures", failures}};
      totals[v].first += ok;
      totals[v].second += int(eps.size());
    }
    j["variants"] = variants;
    j["policies"] = policies;
    list.push_back(j);
  }
  out["objects"] = list;
  json mean = json::object();
  for (const auto& [v, t] : totals) mean[v] = t.second ? double(t.first) / t.second : 0.0;
  out["rate"] = mean;

  if (o.json) {
    std::cout << out.dump(-1, ' ', false, json::error_handler_t::replace) << std::endl;
  } else {
    std::printf("%-22s %-16s", "object", "task");
    for (const auto& v : o.variants) std::printf(" %-13s", v.c_str());
    std::printf(" %-16s %s\n", "policy", "parts (* novel to the affordance model)");
    for (const auto& j : list) {
      std::printf("%-22s %-16s", j["name"].get<std::string>().c_str(), j["task"].get<std::string>().c_str());
      if (j.contains("error")) {
        std::printf(" refused: %s\n", j["error"].get<std::string>().c_str());
        continue;
      }
      for (const auto& v : o.variants) {
        const auto& x = j["variants"].value(v, json::object());
        std::printf(" %2d/%-10d", x.value("successes", 0), x.value("episodes", 0));
      }
      std::string pol, parts;
      for (const auto& p : j["policies"]) pol += (pol.empty() ? "" : ",") + p.get<std::string>();
      for (const auto& p : j["parts"])
        parts += (parts.empty() ? "" : " ") + p["kind"].get<std::string>() + (p["novel"].get<bool>() ? "*" : "");
      std::printf(" %-16s %s\n", pol.c_str(), parts.c_str());
    }
    std::printf("%-39s", "all objects");
    for (const auto& v : o.variants) std::printf(" %-13.3f", mean.value(v, 0.0));
    std::printf("\nreasoner %s%s, grounder %s; %.1f s wall, %.1f s cpu\n", o.reasoner.c_str(),
                o.reasoner == "offline" ? " (the embedded stand-in, not a language model)" : "", o.grounder.c_str(),
                out["wall_s"].get<double>(), pool.cpuS);
  }
  std::fflush(stdout);
  if (!o.out.isEmpty()) {
    QSaveFile f(o.out);
    const QByteArray bytes = QByteArray::fromStdString(out.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
      std::cerr << "adarpg: bench: cannot write " << o.out.toStdString() << "\n";
      return 2;
    }
  }
  return 0;
}

} // namespace adarpg::cli
