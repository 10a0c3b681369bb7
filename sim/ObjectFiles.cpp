#include "sim/ObjectFiles.h"
#include "core/common/Error.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/objects/ObjectExport.h"
#include "sim/physics/World.h"

#include <QDir>

namespace adarpg::sim {

ObjectSummary inspectObjectFile(const std::string& path, std::uint64_t seed) {
  World world;
  DeclaredObject object(world, readObjectFile(path), path, seed);
  ObjectSummary s;
  s.task = object.task();
  s.instruction = object.instruction();
  s.mechanism = object.mechanismSummary();
  for (const auto& part : object.parts())
    s.parts.push_back({part.link, part.kind, part.surface, object.partGeometry(part.link).localBox.sizes()});
  s.successAtRest = object.judge().success;
  return s;
}

std::string exportTaskObject(const std::string& task, std::uint64_t seed, const std::string& dir) {
  const std::string description = embeddedObjectFile(task);
  if (description.empty()) throw Error("object", "task '" + task + "' has no embedded object file");
  const std::string source = ":/objects/" + task + ".json";
  World world;
  DeclaredObject object(world, description, source, seed);
  exportObject(object, description, source, seed, dir);
  return QDir(QString::fromStdString(dir)).filePath("adarpg.json").toStdString();
}

} // namespace adarpg::sim
