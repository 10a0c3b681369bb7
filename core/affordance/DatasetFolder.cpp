#include "core/affordance/DatasetFolder.h"
#include "core/affordance/PartDataset.h"
#include "core/common/Error.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSaveFile>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace adarpg {
namespace {

using json = nlohmann::json;

struct Index {
  json doc;            ///< the whole index.json (format, note, parts)
  QStringList entries; ///< JSON file names, in order
};

/// index.json of `dir`, or one made from the .json/.ply pairs there when it has none.
Index readIndex(const QDir& dir) {
  Index idx;
  QFile f(dir.filePath("index.json"));
  if (f.exists()) {
    if (!f.open(QIODevice::ReadOnly)) throw Error("dataset", "cannot read '" + f.fileName().toStdString() + "'");
    try {
      idx.doc = json::parse(f.readAll().toStdString());
      if (!idx.doc.is_object() || !idx.doc.contains("parts") || !idx.doc.at("parts").is_array())
        throw Error("dataset", "'" + f.fileName().toStdString() + "': field 'parts' must be an array");
      for (const auto& e : idx.doc.at("parts")) idx.entries << QString::fromStdString(e.at("json").get<std::string>());
    } catch (const json::exception& e) {
      throw Error("dataset", "'" + f.fileName().toStdString() + "' is not a valid index: " + e.what());
    }
    return idx;
  }
  idx.doc = json{{"format", "adarpg-part-set 1"}, {"note", ""}, {"parts", json::array()}};
  for (const QString& name : dir.entryList({"*.json"}, QDir::Files, QDir::Name))
    if (QFileInfo::exists(dir.filePath(QFileInfo(name).completeBaseName() + ".ply"))) {
      idx.entries << name;
      idx.doc["parts"].push_back({{"json", name.toStdString()}});
    }
  return idx;
}

void writeIndex(const QDir& dir, const json& doc) {
  const std::string text = doc.dump(1);
  QSaveFile f(dir.filePath("index.json"));
  if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), qint64(text.size())) != qint64(text.size()) || !f.commit())
    throw Error("dataset", "cannot write '" + dir.filePath("index.json").toStdString() + "'");
}

QDir writableFolder(const std::string& dirPath) {
  QDir dir(QString::fromStdString(dirPath));
  if (!dir.exists() && !QDir().mkpath(dir.absolutePath()))
    throw Error("dataset", "cannot create the folder '" + dirPath + "'");
  if (!QFileInfo(dir.absolutePath()).isWritable())
    throw Error("dataset", "the folder '" + dirPath + "' is not writable");
  return dir;
}

json indexEntry(const std::string& name, const LabelledPart& p) {
  return {{"json", name}, {"category", p.category}, {"kind", p.kind}};
}

} // namespace

std::vector<DatasetEntry> listDataset(const std::string& dirPath) {
  const QDir dir(QString::fromStdString(dirPath));
  if (!dir.exists()) throw Error("dataset", "folder '" + dirPath + "' does not exist");
  const Index idx = readIndex(dir);
  std::vector<DatasetEntry> out;
  for (const QString& name : idx.entries) {
    DatasetEntry e;
    e.json = name.toStdString();
    try {
      const LabelledPart p = loadPart(dir.filePath(name).toStdString());
      e.category = p.category;
      e.kind = p.kind;
      e.source = p.source;
      e.points = p.cloud.size();
      e.positives = std::size_t(std::count(p.labels.begin(), p.labels.end(), std::uint8_t(1)));
      e.manual = !p.manual.empty();
      if (e.positives == 0) e.error = "'" + dir.filePath(name).toStdString() + "': no point is labelled positive";
    } catch (const Error& err) {
      e.error = err.what();
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::string appendPart(const std::string& dirPath, const LabelledPart& part) {
  const QDir dir = writableFolder(dirPath);
  Index idx = readIndex(dir);
  // The next number after every numbered file there, listed or not, so nothing is overwritten.
  int next = 0;
  const QRegularExpression numbered("^(\\d{4,})\\.(json|ply)$");
  QStringList names = dir.entryList(QDir::Files);
  names << idx.entries;
  for (const QString& n : names) {
    const auto m = numbered.match(n);
    if (m.hasMatch()) next = std::max(next, m.captured(1).toInt() + 1);
  }
  const QString base = QString("%1").arg(next, 4, 10, QChar('0'));
  const std::string name = (base + ".json").toStdString();
  try {
    writePartFiles(dir.absolutePath().toStdString(), base.toStdString(), part);
    idx.doc["parts"].push_back(indexEntry(name, part));
    writeIndex(dir, idx.doc);
  } catch (const Error&) {
    QFile::remove(dir.filePath(base + ".ply"));
    QFile::remove(dir.filePath(base + ".json"));
    throw;
  }
  return name;
}

void replacePart(const std::string& dirPath, const std::string& name, const LabelledPart& part) {
  const QDir dir = writableFolder(dirPath);
  Index idx = readIndex(dir);
  const int at = int(idx.entries.indexOf(QString::fromStdString(name)));
  if (at < 0) throw Error("dataset", "'" + dirPath + "' lists no part '" + name + "'");
  writePartFiles(dir.absolutePath().toStdString(),
                 QFileInfo(QString::fromStdString(name)).completeBaseName().toStdString(), part);
  idx.doc["parts"][std::size_t(at)] = indexEntry(name, part);
  writeIndex(dir, idx.doc);
}

void removePart(const std::string& dirPath, const std::string& name) {
  const QDir dir = writableFolder(dirPath);
  Index idx = readIndex(dir);
  const int at = int(idx.entries.indexOf(QString::fromStdString(name)));
  if (at < 0) throw Error("dataset", "'" + dirPath + "' lists no part '" + name + "'");
  idx.doc["parts"].erase(std::size_t(at));
  writeIndex(dir, idx.doc);
  const QString base = QFileInfo(QString::fromStdString(name)).completeBaseName();
  QFile::remove(dir.filePath(base + ".json"));
  QFile::remove(dir.filePath(base + ".ply"));
}

std::map<std::string, int> categoryCounts(const std::vector<DatasetEntry>& entries) {
  std::map<std::string, int> out;
  for (const auto& e : entries)
    if (e.error.empty()) ++out[e.category];
  return out;
}

} // namespace adarpg
