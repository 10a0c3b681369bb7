#include "sim/objects/DeclaredObject.h"
#include "core/common/FileRead.h"
#include "core/common/JsonRead.h"
#include "core/common/Error.h"
#include "sim/objects/Mechanism.h"
#include "sim/objects/ObjectDescription.h"
#include "sim/objects/UrdfWriter.h"
#include "sim/physics/UrdfGeometry.h"
#include "sim/physics/World.h"

#include <QFile>
#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace adarpg::sim {

std::string embeddedObjectFile(const std::string& task) {
  QFile f(QString::fromStdString(":/objects/" + task + ".json"));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll().toStdString();
}

std::string readObjectFile(const std::string& path) {
  return readRegularFile(path, kMaxJsonFileBytes, "an object file", "object");
}

namespace {

/// Half the scene camera's default vertical field of view (SceneOptions: 45 degrees).
constexpr double kFramingHalfFov = 22.5 * 3.14159265358979323846 / 180;

/// Bounding box of a link's colliding shapes in the link frame.
Eigen::AlignedBox3d collidingBounds(const LinkSpec& l) {
  Eigen::AlignedBox3d box;
  for (const auto& s : l.shapes) {
    if (!s.collide) continue;
    Eigen::Vector3d half = s.kind == Shape::Kind::Box        ? Eigen::Vector3d(s.size / 2)
                           : s.kind == Shape::Kind::Cylinder ? Eigen::Vector3d(s.size.x(), s.size.x(), s.size.y() / 2)
                                                             : Eigen::Vector3d::Constant(s.size.x());
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(s.rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(s.rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(s.rpy.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const Eigen::Vector3d ext = R.cwiseAbs() * half;
    box.extend(Eigen::Vector3d(s.xyz - ext));
    box.extend(Eigen::Vector3d(s.xyz + ext));
  }
  return box;
}

UrdfGeometry geometryOf(const Shape& s) {
  UrdfGeometry g;
  g.kind = s.kind == Shape::Kind::Box        ? UrdfGeometry::Kind::Box
           : s.kind == Shape::Kind::Cylinder ? UrdfGeometry::Kind::Cylinder
                                             : UrdfGeometry::Kind::Sphere;
  g.size = s.size;
  return g;
}

/// The URDF model of declared links: mass properties are those of the bounding box of the
/// colliding shapes; joints have the limits the file declares.
UrdfDocument urdfOf(const std::string& name, const std::vector<LinkSpec>& links) {
  UrdfDocument doc;
  doc.name = name;
  for (const auto& l : links) {
    UrdfLink link;
    link.name = l.name;
    Eigen::Vector3d com, inertia;
    boxInertia(collidingBounds(l), l.mass, com, inertia);
    UrdfInertial in;
    in.origin.xyz = com;
    in.mass = l.mass;
    in.ixx = inertia.x(), in.iyy = inertia.y(), in.izz = inertia.z();
    link.inertial = in;
    for (std::size_t k = 0; k < l.shapes.size(); ++k) {
      const Shape& s = l.shapes[k];
      const UrdfOrigin origin{s.xyz, s.rpy};
      link.visuals.push_back({origin, geometryOf(s), l.name + "_" + std::to_string(k), s.rgb});
      if (s.collide) link.collisions.push_back({origin, geometryOf(s)});
    }
    doc.links.push_back(std::move(link));
    if (l.joint.empty()) continue;
    UrdfJoint j;
    j.name = l.joint;
    j.type = l.jointType;
    j.origin = {l.jointXyz, l.jointRpy};
    j.parent = l.parent;
    j.child = l.name;
    j.axis = l.axis;
    if (l.jointType != "fixed") j.limit = Eigen::Vector4d(l.lower, l.upper, 50, 5);
    doc.joints.push_back(std::move(j));
  }
  return doc;
}

} // namespace

struct DeclaredObject::Impl {
  World& world;
  std::string source;
  ExpressionContext ctx;
  ObjectReader rd;
  ObjectDescription desc;
  std::string urdf;
  Body* body = nullptr;
  std::unique_ptr<Mechanism> mechanism;
  std::map<std::string, Eigen::AlignedBox3d> partBoxes; ///< of every declared part, built once

  Impl(World& w, std::string src, std::uint64_t seed)
      : world(w), source(std::move(src)), ctx(seed * 0x9E3779B97F4A7C15ull + 1), rd(source, ctx) {}

  /// Bounding box, in its link's frame, of a part's visual shapes: those of its `visuals` only
  /// where it names some (a door's handle, not the whole door), else all of the link's.
  Eigen::AlignedBox3d partBox(const FunctionalPart& part) const {
    Eigen::AlignedBox3d box;
    const auto ids = body->visualIdsOf(body->link(part.link));
    for (const std::int32_t id : ids)
      if (id >= 0 && (part.visuals.empty() || id == ids[1]))
        for (const auto& s : world.visuals()[std::size_t(id)].shapes) box.extend(boundsInLink(s));
    return box;
  }
};

DeclaredObject::DeclaredObject(World& world, const std::string& json, const std::string& source, std::uint64_t seed)
    : d(std::make_unique<Impl>(world, source, seed)) {
  try {
    d->desc = readObjectDescription(json, d->rd);
  } catch (const Json::exception& e) { // a field of another type than the reader checked for
    throw Error("object", source + ": a field has the wrong type (an array, object or boolean expected): " + e.what());
  }
  const ObjectDescription& desc = d->desc;
  std::shared_ptr<urdf::ModelInterface> model = desc.external;
  if (model) {
    d->urdf = desc.externalUrdf;
  } else {
    d->urdf = writeUrdf(urdfOf(desc.task, desc.links));
    model = World::parseUrdf(d->urdf, source);
  }
  try {
    std::vector<VisualRegion> regions;
    for (const auto& p : desc.parts)
      if (!p.visuals.empty()) regions.push_back({p.link, p.visuals});
    d->body = &world.addUrdf(desc.task, *model, desc.pose, true, kGroupObject, desc.meshDir, regions);
  } catch (const Error& e) {
    throw Error("object", source + ": " + (desc.external ? "urdf: " : "links: ") + e.what());
  }
  d->mechanism = std::make_unique<Mechanism>(world, *d->body, desc.links, desc.rules, d->ctx);
  for (std::size_t i = 0; i < desc.parts.size(); ++i) {
    FunctionalPart& p = d->desc.parts[i];
    const std::string field = source + ": parts[" + std::to_string(i) + "]";
    if (!p.visuals.empty() && d->body->regionIds[std::size_t(d->body->link(p.link) + 1)] < 0) {
      std::string names;
      if (const auto link = model->getLink(p.link))
        for (const auto& v : link->visual_array)
          names += (names.empty() ? "" : ", ") + (v->name.empty() ? "(unnamed)" : v->name);
      throw Error("object", field + ".visuals: link '" + p.link + "' has no visual whose name begins with '" +
                                p.visuals + "' (its visuals: " + (names.empty() ? "none" : names) + ")");
    }
    if ((d->partBoxes[p.link] = d->partBox(p)).isEmpty())
      throw Error("object", field + ".link: link '" + p.link + "' has no visual geometry to see or annotate");
    const Eigen::Isometry3d T = world.linkPose(*d->body, d->body->link(p.link));
    if (p.surfaceFrame == "object") { // the link axis nearest to the named object axis, at the start
      const Eigen::Vector3d inLink = T.linear().transpose() * desc.pose.linear() * surfaceAxis(p.surface);
      Eigen::Index k = 0;
      inLink.cwiseAbs().maxCoeff(&k);
      p.surface = std::string(inLink[k] < 0 ? "-" : "+") + "xyz"[k];
    }
    // A face that looks into the table is no surface a hand can reach: the frame was mistaken.
    const Eigen::Vector3d worldNormal = T.linear() * surfaceAxis(p.surface);
    if (worldNormal.z() < -0.7)
      throw Error("object", field + ".surface: '" + p.surface + "' of link '" + p.link +
                                "' faces down into the table (" + (p.surfaceFrame == "object" ? "object" : "link") +
                                " frame); name the face a hand reaches, or set 'surface_frame'");
  }
  frameFirstPart();
  if (!d->mechanism->ruleError().empty()) throw Error("object", source + ": mechanism: " + d->mechanism->ruleError());
  try {
    judge(); // a success check that cannot be evaluated is a broken file, not a failed episode
  } catch (const Error& e) {
    throw Error("object", source + ": success: " + e.what());
  }
}

void DeclaredObject::frameFirstPart() {
  ObjectDescription& desc = d->desc;
  if (!desc.frameLookAt && !desc.frameCamera) return;
  const FunctionalPart& p = desc.parts.front();
  const Eigen::Isometry3d T = d->world.linkPose(*d->body, d->body->link(p.link));
  const Eigen::AlignedBox3d& box = d->partBoxes.at(p.link);
  if (desc.frameLookAt) desc.lookAt = T * box.center();
  if (!desc.frameCamera) return;
  // Facing the part's affordance surface from above and from the side away from the arm's
  // reach (+y), far enough for the part's box to fill at most 70% of the default 45-degree view.
  const Eigen::Vector3d normal = T.linear() * surfaceAxis(p.surface);
  const double radius = 0.5 * box.sizes().norm();
  const double distance = std::clamp(radius / (0.7 * std::sin(kFramingHalfFov)), 0.45, 1.5);
  desc.cameraOffset = distance * (0.7 * normal + Eigen::Vector3d(-0.2, 0.5, 0.5)).normalized();
  // Where the arm stands between that place and the part, the scene's camera tries these at the
  // same distance (SimScene): the other side, higher, along the surface's normal, and level from
  // either side; none below the table or straight above the part.
  desc.cameraAlternatives.clear();
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0.7 * normal + Eigen::Vector3d(-0.2, -0.5, 0.5)),
                                   Eigen::Vector3d(0.7 * normal + Eigen::Vector3d(0, 0.3, 1.0)),
                                   Eigen::Vector3d(normal + Eigen::Vector3d(0, 0, 0.3)),
                                   Eigen::Vector3d(0.4 * normal + Eigen::Vector3d(0, 1, 0.4)),
                                   Eigen::Vector3d(0.4 * normal + Eigen::Vector3d(0, -1, 0.4))}) {
    if (d.norm() < 1e-6 || std::abs(d.normalized().z()) > 0.98) continue; // a view needs an up
    const Eigen::Vector3d offset = distance * d.normalized();
    if (desc.lookAt.z() + offset.z() > 0.05) desc.cameraAlternatives.push_back(offset);
  }
}

DeclaredObject::~DeclaredObject() = default;

std::string DeclaredObject::task() const { return d->desc.task; }
std::string DeclaredObject::instruction() const { return d->desc.instruction; }
std::vector<FunctionalPart> DeclaredObject::parts() const { return d->desc.parts; }
double DeclaredObject::standsUp() const { return d->desc.standsUp; }

PartGeometry DeclaredObject::partGeometry(const std::string& link) const {
  for (const auto& p : d->desc.parts) {
    if (p.link != link) continue;
    PartGeometry g;
    g.T_world_link = d->world.linkPose(*d->body, d->body->link(link));
    g.localBox = d->partBoxes.at(link);
    g.surfaceNormal = surfaceAxis(p.surface);
    return g;
  }
  throw Error("object", d->source + ": '" + link + "' is not a declared part");
}
DeclaredObject::PartJoint DeclaredObject::partJoint(const std::string& link) const {
  std::string at = link;
  for (std::size_t hops = 0; hops <= d->desc.links.size() && !at.empty(); ++hops) {
    const auto l = std::find_if(d->desc.links.begin(), d->desc.links.end(),
                                [&](const LinkSpec& s) { return s.name == at; });
    if (l == d->desc.links.end()) break;
    if (l->movable()) return {l->joint, l->jointType, l->lower, l->upper, l->start};
    at = l->parent;
  }
  return {};
}

Eigen::Vector3d DeclaredObject::lookAt() const { return d->desc.lookAt; }
Eigen::Vector3d DeclaredObject::cameraOffset() const { return d->desc.cameraOffset; }
std::vector<Eigen::Vector3d> DeclaredObject::cameraAlternatives() const { return d->desc.cameraAlternatives; }
const std::string& DeclaredObject::urdf() const { return d->urdf; }

double DeclaredObject::jointPosition(const std::string& joint) const {
  if (!d->mechanism->movable(joint)) throw Error("object", d->source + ": no movable joint '" + joint + "'");
  return d->mechanism->position(joint);
}

double DeclaredObject::value(const std::string& name) const {
  if (!d->ctx.has(name)) throw Error("object", d->source + ": no parameter or state '" + name + "'");
  return d->ctx.get(name);
}

bool DeclaredObject::locked(const std::string& joint) const { return d->mechanism->locked(joint); }

Verdict DeclaredObject::judge() const {
  d->mechanism->updateJointVariables();
  Verdict v;
  const Json& s = d->desc.success;
  v.success = d->rd.holds(d->rd.str(s, "when", "success"));
  v.progress = d->rd.num(s, "value", "success", 0.0);
  v.threshold = d->rd.num(s, "threshold", "success", 0.0);
  v.quantity = s.value("quantity", std::string("progress"));
  v.mechanism = mechanismSummary();
  return v;
}

std::string DeclaredObject::mechanismSummary() const {
  std::ostringstream m;
  m.precision(4);
  m << "hidden:";
  for (const auto& name : d->desc.hidden) m << ' ' << name << '=' << d->ctx.get(name);
  if (!d->desc.stateNames.empty()) {
    m << "; state:";
    for (const auto& n : d->desc.stateNames) m << ' ' << n << '=' << d->ctx.get(n);
  }
  m << "; joints:";
  for (const auto& [name, link] : d->mechanism->joints())
    m << ' ' << name << '=' << d->body->mb->getJointPos(link) << (locked(name) ? " (locked)" : "");
  if (!d->mechanism->ruleError().empty()) m << "; rule error: " << d->mechanism->ruleError();
  return m.str();
}

} // namespace adarpg::sim
