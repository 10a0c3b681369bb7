#include "sim/physics/UrdfGeometry.h"
#include "core/common/Error.h"
#include "sim/physics/CollisionShapes.h"
#include "sim/physics/MeshFile.h"
#include "sim/physics/UrdfPose.h"

#include <QXmlStreamReader>
#include <QXmlStreamWriter>
#include <urdf_model/model.h>

namespace adarpg::sim {

std::string withCompleteJointLimits(const std::string& xml) {
  QXmlStreamReader in(QByteArray::fromStdString(xml));
  QByteArray bytes;
  QXmlStreamWriter out(&bytes);
  bool changed = false;
  while (!in.atEnd()) {
    in.readNext();
    if (in.hasError()) return xml; // urdfdom reports what is wrong with it
    if (in.isStartElement() && in.name() == QLatin1String("limit")) {
      QXmlStreamAttributes a = in.attributes();
      if (!a.hasAttribute("effort") || !a.hasAttribute("velocity")) {
        changed = true;
        out.writeStartElement(in.qualifiedName().toString());
        // Large enough never to bind: the object's own mechanism rules resist the arm.
        if (!a.hasAttribute("effort")) a.append("effort", "1000");
        if (!a.hasAttribute("velocity")) a.append("velocity", "100");
        out.writeAttributes(a);
        continue;
      }
    }
    out.writeCurrentToken(in);
  }
  return changed ? bytes.toStdString() : xml;
}

std::optional<VisualShape> shapeOf(const urdf::GeometrySharedPtr& g, const std::string& meshDir,
                                   const std::string& field) {
  if (!g) return std::nullopt;
  VisualShape s;
  switch (g->type) {
  case urdf::Geometry::BOX: {
    const auto* b = static_cast<const urdf::Box*>(g.get());
    s.kind = VisualShape::Kind::Box;
    s.size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
    break;
  }
  case urdf::Geometry::CYLINDER: {
    const auto* cy = static_cast<const urdf::Cylinder*>(g.get());
    s.kind = VisualShape::Kind::Cylinder;
    s.size = Eigen::Vector3d(cy->radius, cy->length, 0);
    break;
  }
  case urdf::Geometry::SPHERE:
    s.kind = VisualShape::Kind::Sphere;
    s.size = Eigen::Vector3d(static_cast<const urdf::Sphere*>(g.get())->radius, 0, 0);
    break;
  case urdf::Geometry::MESH: {
    const auto* m = static_cast<const urdf::Mesh*>(g.get());
    s.kind = VisualShape::Kind::Mesh;
    s.size = Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z);
    if (!(s.size.minCoeff() > 0)) throw Error("object", field + ": mesh scale must be positive");
    s.mesh = loadMesh(resolveMeshPath(m->filename, meshDir, field), meshDir);
    break;
  }
  default: return std::nullopt;
  }
  // A primitive with no extent renders nothing and collides with nothing: the first camera
  // frame would be empty, far from the file's mistake.
  const int extents = s.kind == VisualShape::Kind::Box ? 3 : s.kind == VisualShape::Kind::Cylinder ? 2 : 1;
  if (s.kind != VisualShape::Kind::Mesh && !(s.size.head(extents).minCoeff() > 0 && s.size.allFinite()))
    throw Error("object",
                field + ": a box's size, a cylinder's radius and length and a sphere's radius must be positive");
  return s;
}

namespace {

void scale(urdf::Vector3& v, double s) {
  v.x *= s;
  v.y *= s;
  v.z *= s;
}

void scaleGeometry(urdf::Geometry* g, double s) {
  if (!g) return;
  switch (g->type) {
  case urdf::Geometry::BOX: scale(static_cast<urdf::Box*>(g)->dim, s); break;
  case urdf::Geometry::CYLINDER:
    static_cast<urdf::Cylinder*>(g)->radius *= s;
    static_cast<urdf::Cylinder*>(g)->length *= s;
    break;
  case urdf::Geometry::SPHERE: static_cast<urdf::Sphere*>(g)->radius *= s; break;
  case urdf::Geometry::MESH: scale(static_cast<urdf::Mesh*>(g)->scale, s); break;
  }
}

} // namespace

void scaleModel(urdf::ModelInterface& model, double s) {
  if (s == 1) return;
  for (auto& [name, link] : model.links_) {
    for (auto& v : link->visual_array) {
      scale(v->origin.position, s);
      scaleGeometry(v->geometry.get(), s);
    }
    for (auto& c : link->collision_array) {
      scale(c->origin.position, s);
      scaleGeometry(c->geometry.get(), s);
    }
    if (auto& in = link->inertial) {
      scale(in->origin.position, s);
      in->mass *= s * s * s;
      const double k = s * s * s * s * s;
      for (double* i : {&in->ixx, &in->ixy, &in->ixz, &in->iyy, &in->iyz, &in->izz}) *i *= k;
    }
  }
  for (auto& [name, joint] : model.joints_) {
    scale(joint->parent_to_joint_origin_transform.position, s);
    if (joint->type == urdf::Joint::PRISMATIC && joint->limits) {
      joint->limits->lower *= s;
      joint->limits->upper *= s;
    }
  }
}

void boxInertia(const Eigen::AlignedBox3d& box, double mass, Eigen::Vector3d& com, Eigen::Vector3d& inertia) {
  if (box.isEmpty()) {
    com.setZero();
    inertia = Eigen::Vector3d::Constant(1e-3);
    return;
  }
  com = box.center();
  const Eigen::Vector3d d = box.sizes();
  inertia = Eigen::Vector3d(d.y() * d.y() + d.z() * d.z(), d.x() * d.x() + d.z() * d.z(),
                            d.x() * d.x() + d.y() * d.y()) *
            (mass / 12.0);
  inertia = inertia.cwiseMax(Eigen::Vector3d::Constant(1e-3));
}

void fillMissingInertia(urdf::ModelInterface& model, const std::string& meshDir,
                        const std::function<double(const std::string&, double)>& massOf) {
  for (auto& [name, link] : model.links_) {
    if (link->inertial) continue;
    Eigen::AlignedBox3d box;
    double volume = 0;
    auto extendBy = [&](const auto& elements, const char* what) { // collisions or visuals
      for (const auto& e : elements)
        if (auto shape = shapeOf(e->geometry, meshDir, "link '" + name + "' " + what)) {
          shape->origin = toEigen(e->origin);
          box.extend(boundsInLink(*shape));
          volume += collisionVolume(*shape);
        }
    };
    if (!link->collision_array.empty())
      extendBy(link->collision_array, "collision");
    else
      extendBy(link->visual_array, "visual");
    const double mass = massOf(name, volume);
    Eigen::Vector3d com, inertia;
    boxInertia(box, mass, com, inertia);
    auto in = std::make_shared<urdf::Inertial>();
    in->mass = mass;
    in->origin.position = urdf::Vector3(com.x(), com.y(), com.z());
    in->ixx = inertia.x();
    in->iyy = inertia.y();
    in->izz = inertia.z();
    link->inertial = in;
  }
}

} // namespace adarpg::sim
