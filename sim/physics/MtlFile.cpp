#include "sim/physics/MtlFile.h"
#include "core/common/PrintableText.h"

#include <QByteArray>
#include <QList>

#include <algorithm>
#include <cmath>
#include <set>

namespace adarpg::sim {
namespace {

std::string quoted(const QByteArray& text) {
  const std::string s = text.left(60).toStdString();
  return "'" + printable(s) + (text.size() > 60 ? "...'" : "'");
}

/// A `Kd`: one grey value or r g b, all finite; anything else (spectral and xyz forms) is none.
std::optional<Eigen::Vector3f> colourOf(const QList<QByteArray>& fields) {
  if (fields.size() != 2 && fields.size() != 4) return std::nullopt;
  Eigen::Vector3f c;
  for (int k = 0; k < 3; ++k) {
    bool ok = false;
    const double v = fields[std::min<qsizetype>(k + 1, fields.size() - 1)].toDouble(&ok);
    if (!ok || !std::isfinite(v)) return std::nullopt;
    c[k] = float(std::clamp(v, 0.0, 1.0));
  }
  return c;
}

/// The file a `map_Kd` names: the rest of the line when it has no options (a name may hold
/// spaces), else its last word (options such as `-s 1 1 1` come before the name).
QByteArray textureName(const QByteArray& line, const QList<QByteArray>& fields) {
  const bool options = std::any_of(fields.begin() + 1, fields.end(),
                                   [](const QByteArray& f) { return f.startsWith('-'); });
  if (options) return fields.back();
  return line.mid(fields.front().size()).trimmed();
}

} // namespace

std::vector<MtlEntry> parseMtl(const std::string& text, std::vector<std::string>& problems) {
  std::vector<MtlEntry> entries;
  std::set<std::string> names;
  std::size_t current = 0; // the entry being defined, while `open`
  bool open = false;
  bool skipping = false; // inside a second definition of a name
  auto problem = [&](int lineNo, const std::string& what) {
    if (problems.size() < kMaxMtlProblems) problems.push_back("line " + std::to_string(lineNo) + ": " + what);
  };
  const QList<QByteArray> lines = QByteArray::fromStdString(text).split('\n');
  for (int i = 0; i < lines.size(); ++i) {
    const int lineNo = i + 1;
    const QByteArray line = lines[i].trimmed();
    if (line.isEmpty() || line.startsWith('#')) continue;
    const QList<QByteArray> fields = line.simplified().split(' ');
    const QByteArray& key = fields.front();
    if (key == "newmtl") {
      const QByteArray name = line.mid(key.size()).trimmed();
      if (name.isEmpty()) {
        problem(lineNo, "newmtl without a name");
        open = false;
        skipping = true;
        continue;
      }
      skipping = !names.insert(name.toStdString()).second;
      open = !skipping;
      if (skipping) continue;
      current = entries.size();
      entries.push_back(MtlEntry{name.toStdString(), std::nullopt, {}});
    } else if (key == "Kd" || key == "map_Kd") {
      if (skipping) continue;
      if (!open) {
        problem(lineNo, key.toStdString() + " before any newmtl");
        continue;
      }
      if (key == "Kd") {
        if (auto c = colourOf(fields))
          entries[current].kd = c;
        else
          problem(lineNo, "Kd needs one or three finite numbers, not " + quoted(line));
      } else {
        const QByteArray name = fields.size() > 1 ? textureName(line, fields) : QByteArray();
        if (name.isEmpty() || name.startsWith('-'))
          problem(lineNo, "map_Kd without a file name");
        else
          entries[current].mapKd = name.toStdString();
      }
    }
  }
  return entries;
}

} // namespace adarpg::sim
