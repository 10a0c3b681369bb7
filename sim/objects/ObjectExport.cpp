#include "sim/objects/ObjectExport.h"
#include "core/common/JsonRead.h"
#include "core/common/AtomicFolder.h"
#include "core/common/Error.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/objects/UrdfWriter.h"
#include "sim/physics/World.h"

#include <QSaveFile>
#include <nlohmann/json.hpp>
#include <urdf_model/model.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <map>
#include <sstream>

namespace adarpg::sim {
namespace {

Eigen::Vector3d vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

UrdfOrigin originOf(const urdf::Pose& p) {
  UrdfOrigin o;
  o.xyz = vec(p.position);
  p.rotation.getRPY(o.rpy.x(), o.rpy.y(), o.rpy.z());
  return o;
}

/// Writes the primitive `g` as a triangulated OBJ file (cylinders along z, as in URDF).
void writeMesh(const urdf::Geometry& g, const QString& path) {
  vtkNew<vtkTransformPolyDataFilter> place;
  vtkNew<vtkTransform> turn;
  switch (g.type) {
  case urdf::Geometry::BOX: {
    const auto& b = static_cast<const urdf::Box&>(g);
    vtkNew<vtkCubeSource> s;
    s->SetXLength(b.dim.x);
    s->SetYLength(b.dim.y);
    s->SetZLength(b.dim.z);
    place->SetInputConnection(s->GetOutputPort());
    break;
  }
  case urdf::Geometry::CYLINDER: {
    const auto& c = static_cast<const urdf::Cylinder&>(g);
    vtkNew<vtkCylinderSource> s;
    s->SetRadius(c.radius);
    s->SetHeight(c.length);
    s->SetResolution(32);
    s->CappingOn();
    turn->RotateX(90); // VTK's cylinder runs along y
    place->SetInputConnection(s->GetOutputPort());
    break;
  }
  case urdf::Geometry::SPHERE: {
    vtkNew<vtkSphereSource> s;
    s->SetRadius(static_cast<const urdf::Sphere&>(g).radius);
    s->SetThetaResolution(32);
    s->SetPhiResolution(20);
    place->SetInputConnection(s->GetOutputPort());
    break;
  }
  default: throw Error("object", "export: only box, cylinder and sphere shapes are exported");
  }
  place->SetTransform(turn);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(place->GetOutputPort());
  vtkNew<vtkOBJWriter> writer;
  writer->SetInputConnection(triangles->GetOutputPort());
  const QByteArray name = path.toLocal8Bit();
  writer->SetFileName(name.constData());
  if (writer->Write() != 1) throw Error("object", "export: cannot write " + path.toStdString());
}

/// A key naming a primitive's kind and size, so that equal shapes share one mesh file.
std::string shapeKey(const urdf::Geometry& g) {
  std::ostringstream k;
  k.precision(9);
  switch (g.type) {
  case urdf::Geometry::BOX: {
    const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
    k << "box " << d.x << ' ' << d.y << ' ' << d.z;
    break;
  }
  case urdf::Geometry::CYLINDER:
    k << "cylinder " << static_cast<const urdf::Cylinder&>(g).radius << ' '
      << static_cast<const urdf::Cylinder&>(g).length;
    break;
  case urdf::Geometry::SPHERE: k << "sphere " << static_cast<const urdf::Sphere&>(g).radius; break;
  default: k << "other";
  }
  return k.str();
}

void save(const QString& path, const std::string& bytes) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes.data(), qint64(bytes.size())) != qint64(bytes.size()) ||
      !f.commit())
    throw Error("object", "export: cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
}

const char* jointType(int t) {
  switch (t) {
  case urdf::Joint::REVOLUTE: return "revolute";
  case urdf::Joint::CONTINUOUS: return "continuous";
  case urdf::Joint::PRISMATIC: return "prismatic";
  default: return "fixed";
  }
}

} // namespace

void exportObject(const DeclaredObject& object, const std::string& description, const std::string& source,
                  std::uint64_t seed, const std::string& dir) {
  auto sidecar = parseJsonOrDiscarded<nlohmann::ordered_json>(description);
  if (sidecar.is_discarded() || !sidecar.is_object() || !sidecar.contains("links"))
    throw Error("object", "export: " + source + " is not an object file with links");
  const auto model = World::parseUrdf(object.urdf(), source);

  replaceFolder(dir, {"adarpg.json", "mobility.urdf", "textured_objs"}, "object", [&](const QDir& out) {
    if (!out.mkpath("textured_objs"))
      throw Error("object", "export: cannot create " + out.filePath("textured_objs").toStdString());
    std::map<std::string, std::string> meshes; // shape key -> file name in the folder
    auto meshFor = [&](const urdf::Geometry& g) {
      const std::string key = shapeKey(g);
      auto it = meshes.find(key);
      if (it != meshes.end()) return it->second;
      const std::string file = "textured_objs/original-" + std::to_string(meshes.size() + 1) + ".obj";
      writeMesh(g, out.filePath(QString::fromStdString(file)));
      return meshes[key] = file;
    };

    UrdfDocument doc;
    doc.name = model->getName();
    auto mesh = [&](const urdf::Geometry& g) {
      UrdfGeometry m;
      m.kind = UrdfGeometry::Kind::Mesh;
      m.mesh = meshFor(g);
      return m;
    };
    std::vector<urdf::LinkSharedPtr> links;
    model->getLinks(links);
    for (const auto& l : links) {
      UrdfLink& link = doc.links.emplace_back();
      link.name = l->name;
      if (const auto& in = l->inertial)
        link.inertial = UrdfInertial{
            originOf(in->origin), in->mass, in->ixx, in->ixy, in->ixz, in->iyy, in->iyz, in->izz};
      for (const auto& v : l->visual_array) {
        UrdfVisual& visual = link.visuals.emplace_back();
        visual.origin = originOf(v->origin);
        visual.geometry = mesh(*v->geometry);
        if (const auto& m = v->material) {
          visual.material = m->name;
          visual.rgb = Eigen::Vector3d(m->color.r, m->color.g, m->color.b);
        }
      }
      for (const auto& c : l->collision_array) link.collisions.push_back({originOf(c->origin), mesh(*c->geometry)});
    }
    for (const auto& [name, j] : model->joints_) {
      UrdfJoint& joint = doc.joints.emplace_back();
      joint.name = name;
      joint.type = jointType(j->type);
      joint.origin = originOf(j->parent_to_joint_origin_transform);
      joint.parent = j->parent_link_name;
      joint.child = j->child_link_name;
      joint.axis = vec(j->axis);
      if (j->limits && j->type != urdf::Joint::FIXED)
        joint.limit = Eigen::Vector4d(j->limits->lower, j->limits->upper, j->limits->effort, j->limits->velocity);
    }
    save(out.filePath("mobility.urdf"), writeUrdf(doc));

    // The sidecar keeps everything but the links, with every parameter fixed at its value for
    // `seed`: the joint limits and shapes in the URDF were drawn with the hidden mechanism (a
    // lever points the way it turns), so the export is seed `seed`'s object whatever seed
    // later builds it.
    sidecar.erase("links");
    if (sidecar.contains("parameters"))
      for (auto& [name, value] : sidecar["parameters"].items()) value = object.value(name);
    sidecar["urdf"] = "mobility.urdf";
    sidecar["placement"] = "origin"; // the base stands where the source's did, not moved onto its bounds
    sidecar["exported"] = {{"from", source}, {"seed", seed}};
    save(out.filePath("adarpg.json"), sidecar.dump(2) + "\n");
  });
}

} // namespace adarpg::sim
