#include "sim/objects/ModelLinks.h"
#include "core/common/Error.h"
#include "core/common/JsonRead.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/objects/Expression.h"
#include "sim/objects/ObjectExport.h"
#include "sim/physics/World.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <nlohmann/json.hpp>

#include <memory>

namespace adarpg::sim {
namespace {

/// The URDF file a path names, the scale of its lengths and, for a declared object, the folder
/// it was exported into (removed with it).
struct ResolvedModel {
  std::string urdf;
  double scale = 1;
  std::shared_ptr<QTemporaryDir> scratch;
};

ResolvedModel urdfFile(const QString& path) {
  ResolvedModel r;
  r.urdf = path.toStdString();
  return r;
}

/// An object file's `scale`: a number or an expression over its parameters.
double sidecarScale(const nlohmann::json& j, const DeclaredObject& object, std::uint64_t seed) {
  if (!j.contains("scale")) return 1;
  if (j["scale"].is_number()) return j["scale"].get<double>();
  ExpressionContext ctx(seed);
  if (j.contains("parameters") && j["parameters"].is_object())
    for (const auto& [name, value] : j["parameters"].items()) ctx.set(name, object.value(name));
  return ctx.eval(j["scale"].get<std::string>());
}

ResolvedModel resolveObjectFile(const std::string& path, std::uint64_t seed) {
  const std::string text = readObjectFile(path);
  World world;
  DeclaredObject object(world, text, path, seed); // checked as a scene would check it
  const auto j = parseJsonOrDiscarded<nlohmann::json>(text);
  ResolvedModel r;
  if (j.contains("urdf")) {
    r.urdf = QFileInfo(QString::fromStdString(path))
                 .absoluteDir()
                 .filePath(QString::fromStdString(j["urdf"].get<std::string>()))
                 .toStdString();
    r.scale = sidecarScale(j, object, seed);
    return r;
  }
  // Primitive links: exported as meshes (in metres) for this seed, into a folder of our own.
  r.scratch = std::make_shared<QTemporaryDir>();
  if (!r.scratch->isValid()) throw Error("object", "cannot make a temporary folder to export '" + path + "' into");
  const std::string dir = r.scratch->filePath(QStringLiteral("model")).toStdString();
  exportObject(object, text, path, seed, dir);
  r.urdf = QDir(QString::fromStdString(dir)).filePath(QStringLiteral("mobility.urdf")).toStdString();
  return r;
}

ResolvedModel resolveModel(const std::string& path, std::uint64_t seed) {
  const QFileInfo fi(QString::fromStdString(path));
  if (!fi.exists()) throw Error("object", "'" + path + "' does not exist");
  if (fi.isDir()) {
    const QDir d(fi.absoluteFilePath());
    if (d.exists(QStringLiteral("adarpg.json")))
      return resolveObjectFile(d.filePath(QStringLiteral("adarpg.json")).toStdString(), seed);
    if (d.exists(QStringLiteral("mobility.urdf"))) return urdfFile(d.filePath(QStringLiteral("mobility.urdf")));
    const QStringList urdfs = d.entryList({QStringLiteral("*.urdf")}, QDir::Files);
    if (urdfs.size() == 1) return urdfFile(d.filePath(urdfs.front()));
    throw Error("object", "the folder '" + path + "' holds no adarpg.json, no mobility.urdf and not one .urdf file");
  }
  if (fi.suffix().compare(QStringLiteral("json"), Qt::CaseInsensitive) == 0) return resolveObjectFile(path, seed);
  return urdfFile(QString::fromStdString(path));
}

} // namespace

std::vector<UrdfLinkInfo> modelLinks(const std::string& path, std::uint64_t seed) {
  return urdfLinks(resolveModel(path, seed).urdf);
}

PartCloud sampleModelLink(const std::string& path, const std::string& link, const LinkSampling& sampling) {
  const ResolvedModel m = resolveModel(path, sampling.seed);
  LinkSampling s = sampling;
  s.scale = static_cast<float>(m.scale * sampling.scale);
  return sampleUrdfLink(m.urdf, link, s);
}

std::string modelLinkSourceName(const std::string& path, const std::string& link, const LinkSampling& sampling) {
  return "urdf:" + path + ":" + link + (sampling.singleView ? ":view" : ":full") +
         ":seed=" + std::to_string(sampling.seed);
}

ModelLinkSource modelLinkSource() {
  ModelLinkSource source;
  source.links = [](const std::string& path, std::uint64_t seed) {
    std::vector<ModelLink> out;
    for (const UrdfLinkInfo& l : modelLinks(path, seed)) out.push_back({l.name, l.parent, l.meshes});
    return out;
  };
  source.sample = [](const std::string& path, const std::string& link, const LinkSurfaceOptions& o) {
    LinkSampling s;
    s.singleView = o.singleView;
    s.seed = o.seed;
    s.points = o.points;
    return SampledLink{sampleModelLink(path, link, s), modelLinkSourceName(path, link, s)};
  };
  return source;
}

} // namespace adarpg::sim
