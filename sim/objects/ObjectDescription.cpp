#include "sim/objects/ObjectDescription.h"
#include "core/common/FileRead.h"
#include "core/common/JsonRead.h"
#include "sim/physics/MeshFile.h"
#include "sim/objects/FieldCheck.h"
#include "sim/objects/JointOverrides.h"
#include "sim/objects/Placement.h"
#include "sim/objects/ScrewThreads.h"
#include "sim/physics/UrdfGeometry.h"
#include "sim/physics/World.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace adarpg::sim {

Eigen::Vector3d surfaceAxis(const std::string& name) {
  if (name.size() != 2 || (name[0] != '+' && name[0] != '-')) return Eigen::Vector3d::Zero();
  const int axis = name[1] == 'x' ? 0 : name[1] == 'y' ? 1 : name[1] == 'z' ? 2 : -1;
  if (axis < 0) return Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[axis] = name[0] == '+' ? 1 : -1;
  return v;
}

namespace {

/// Range given to a continuous joint: free for any turn a policy can make.
constexpr double kFreeTurn = 1e4;
/// Density (kg/m^3) that gives a URDF link without `<inertial>` its mass from the volume of its
/// collision hulls: between wood and plastic, and low because hulls close hollow parts.
constexpr double kDefaultDensity = 300;
/// Full turns that unscrew a cap whose file does not say (thread_turns).
constexpr double kThreadTurns = 1;
/// Lightest link a computed mass gives (kg): the solver stays stable with the inertia floor.
constexpr double kMassFloor = 0.02;

/// A task name: it names record folders and benchmark rows.
bool isIdentifier(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

/// Reads one file into its description; the names of links and joints seen so far are kept
/// for the checks of the fields that refer to them.
class DescriptionReader {
public:
  DescriptionReader(const ObjectReader& rd, ObjectDescription& out) : rd_(rd), ctx_(rd.context()), d_(out) {}

  void read(const std::string& text);

private:
  void readParameters(const Json& j);
  void readPlacement(const Json& j);
  void readLinks(const Json& j);
  void readUrdf(const Json& j);
  Shape readShape(const Json& sj, const std::string& sf);
  void readParts(const Json& j);
  void readMechanism(const Json& j);
  void readThreads(const Json& j);

  const ObjectReader& rd_;
  ExpressionContext& ctx_;
  ObjectDescription& d_;
  std::set<std::string> names_, joints_;
};

void DescriptionReader::read(const std::string& text) {
  Json j;
  try {
    j = parseJson<Json>(text);
  } catch (const Json::parse_error& e) {
    rd_.fail("(document)", std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) rd_.fail("(document)", "expected a JSON object");
  if (j.contains("urdf") && j.contains("links")) rd_.fail("urdf", "give the object's links or a URDF file, not both");
  if (j.contains("urdf"))
    checkKnownFields(rd_, j, "(document)",
                     {"task",         "instruction", "parameters", "state",   "hidden",         "pose",
                      "placement",    "look_at",     "camera",     "urdf",    "scale",          "link_mass",
                      "masses",       "density",     "start",      "limits",  "joint_friction", "joint_damping",
                      "thread_turns", "parts",       "mechanism",  "success", "exported"});
  else
    checkKnownFields(rd_, j, "(document)",
                     {"task", "instruction", "parameters", "state", "hidden", "pose", "look_at", "camera", "links",
                      "start", "limits", "parts", "mechanism", "success"});
  d_.task = rd_.str(j, "task", "(document)");
  if (!isIdentifier(d_.task))
    rd_.fail("task", "'" + d_.task + "' is not a task name (lower-case letters, digits, '_' and '-')");
  d_.instruction = rd_.str(j, "instruction", "(document)");
  readParameters(j);
  readPlacement(j);
  if (j.contains("urdf")) {
    readUrdf(j);
  } else {
    readLinks(j);
    applyJointOverrides(rd_, j, d_.links);
  }
  d_.lookAt = d_.pose * d_.lookAt;
  readParts(j);
  readMechanism(j);
  if (d_.external) readThreads(j);
  if (!j.contains("success") || !j["success"].is_object())
    rd_.fail("success", "expected an object with 'when', 'value', 'threshold', 'quantity'");
  d_.success = j["success"];
  checkKnownFields(rd_, d_.success, "success", {"when", "value", "threshold", "quantity"});
  rd_.str(d_.success, "when", "success");
  for (const char* key : {"value", "threshold"})
    if (!d_.success.contains(key))
      rd_.fail(std::string("success.") + key,
               "missing: the check reports its measured value and the threshold it must pass");
}

void DescriptionReader::readParameters(const Json& j) {
  if (j.contains("parameters")) {
    if (!j["parameters"].is_object()) rd_.fail("parameters", "expected an object of name: expression");
    for (const auto& [name, v] : j["parameters"].items()) ctx_.set(name, rd_.num(v, "parameters." + name));
  }
  if (j.contains("state")) { // mechanism variables the rules may change
    for (const auto& [name, v] : j["state"].items()) {
      ctx_.set(name, rd_.num(v, "state." + name));
      d_.stateNames.push_back(name);
    }
  }
  if (j.contains("hidden"))
    for (const auto& h : j["hidden"]) {
      if (!h.is_string() || !ctx_.has(h.get<std::string>())) rd_.fail("hidden", "names must be declared parameters");
      d_.hidden.push_back(h.get<std::string>());
    }
}

void DescriptionReader::readPlacement(const Json& j) {
  if (j.contains("pose") && !j["pose"].is_object()) rd_.fail("pose", "expected an object with 'xyz' and 'yaw'");
  const Json& place = j.contains("pose") ? j["pose"] : Json::object();
  checkKnownFields(rd_, place, "pose", {"xyz", "yaw", "rpy", "up"});
  d_.pose.translation() = rd_.vec3(place, "xyz", "pose", Eigen::Vector3d(0.5, 0, 0));
  d_.pose.linear() = readOrientation(rd_, place);
  // look_at is in the object's frame: turned into the world once the pose is final (readUrdf
  // moves a sidecar's model onto the table).
  d_.lookAt = rd_.vec3(j, "look_at", "(document)", Eigen::Vector3d(0, 0, 0.1));
  // Above and in front of the object, looking down at about 64 degrees, clear of the arm.
  d_.cameraOffset = rd_.vec3(j, "camera", "(document)", Eigen::Vector3d(0.22, 0.10, 0.50));
  if (d_.cameraOffset.norm() < 0.1) rd_.fail("camera", "the camera must stand at least 0.1 m from what it looks at");
  d_.frameLookAt = j.contains("urdf") && !j.contains("look_at");
  d_.frameCamera = j.contains("urdf") && !j.contains("camera");
}

void DescriptionReader::readParts(const Json& j) {
  static const std::set<std::string> kinds = {"handle", "knob", "cap", "lid", "button", "switch"};
  if (!j.contains("parts") || !j["parts"].is_array() || j["parts"].empty())
    rd_.fail("parts", "expected a non-empty array");
  for (std::size_t i = 0; i < j["parts"].size(); ++i) {
    const std::string field = "parts[" + std::to_string(i) + "]";
    checkKnownFields(rd_, j["parts"][i], field,
                     {"link", "kind", "surface", "surface_frame", "name", "aliases", "visuals"});
    FunctionalPart p;
    p.link = rd_.str(j["parts"][i], "link", field);
    p.kind = rd_.str(j["parts"][i], "kind", field);
    if (!names_.count(p.link)) rd_.fail(field + ".link", "no link named '" + p.link + "'");
    p.surface = rd_.str(j["parts"][i], "surface", field, "+z");
    if (surfaceAxis(p.surface).isZero())
      rd_.fail(field + ".surface", "'" + p.surface + "' is not one of +x, -x, +y, -y, +z, -z");
    if (!kinds.count(p.kind))
      rd_.fail(field + ".kind", "unknown part kind '" + p.kind + "' (handle, knob, cap, lid, button, switch)");
    p.surfaceFrame = rd_.str(j["parts"][i], "surface_frame", field, "link");
    if (p.surfaceFrame != "link" && p.surfaceFrame != "object")
      rd_.fail(field + ".surface_frame", "'" + p.surfaceFrame + "' is not 'link' or 'object'");
    p.visuals = rd_.str(j["parts"][i], "visuals", field, "");
    if (j["parts"][i].contains("visuals") && p.visuals.empty()) rd_.fail(field + ".visuals", "must not be empty");
    p.name = rd_.str(j["parts"][i], "name", field, p.kind);
    if (p.name.empty()) rd_.fail(field + ".name", "must not be empty");
    if (j["parts"][i].contains("aliases")) {
      const Json& a = j["parts"][i]["aliases"];
      if (!a.is_array()) rd_.fail(field + ".aliases", "expected an array of strings");
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!a[k].is_string() || a[k].get<std::string>().empty())
          rd_.fail(field + ".aliases[" + std::to_string(k) + "]", "expected a non-empty string");
        p.aliases.push_back(a[k].get<std::string>());
      }
    }
    d_.parts.push_back(p);
  }
}

void DescriptionReader::readMechanism(const Json& j) {
  if (!j.contains("mechanism")) return;
  static const std::map<std::string, Rule::Kind> kinds = {{"lock", Rule::Kind::Lock},
                                                          {"friction", Rule::Kind::Friction},
                                                          {"spring", Rule::Kind::Spring},
                                                          {"set", Rule::Kind::Set}};
  for (std::size_t i = 0; i < j["mechanism"].size(); ++i) {
    const Json& mj = j["mechanism"][i];
    const std::string field = "mechanism[" + std::to_string(i) + "]";
    checkKnownFields(rd_, mj, field,
                     {"type", "joint", "while", "latch", "force", "stiffness", "rest", "name", "when", "value"});
    const std::string type = rd_.str(mj, "type", field);
    const auto kind = kinds.find(type);
    if (kind == kinds.end()) rd_.fail(field + ".type", "unknown rule '" + type + "' (lock, friction, spring, set)");
    Rule r;
    r.kind = kind->second;
    if (r.kind != Rule::Kind::Set) {
      r.joint = rd_.str(mj, "joint", field);
      if (!joints_.count(r.joint)) rd_.fail(field + ".joint", "no joint named '" + r.joint + "'");
      if (std::none_of(d_.links.begin(), d_.links.end(),
                       [&](const LinkSpec& l) { return l.joint == r.joint && l.movable(); }))
        rd_.fail(field + ".joint", "joint '" + r.joint + "' is fixed: a " + type + " acts on a movable joint");
    }
    switch (r.kind) {
    case Rule::Kind::Lock:
      r.when = rd_.str(mj, "while", field);
      r.latch = mj.value("latch", false);
      break;
    case Rule::Kind::Friction:
      r.value = rd_.num(mj, "force", field, 0.0);
      if (r.value < 0) rd_.fail(field + ".force", "must not be negative");
      break;
    case Rule::Kind::Spring:
      r.value = rd_.num(mj, "stiffness", field, 0.0);
      r.rest = rd_.num(mj, "rest", field, 0.0);
      break;
    case Rule::Kind::Set:
      r.name = rd_.str(mj, "name", field);
      if (!ctx_.has(r.name)) rd_.fail(field + ".name", "'" + r.name + "' is not a declared state variable");
      r.when = rd_.str(mj, "when", field);
      r.value = rd_.num(mj, "value", field, 0.0);
      break;
    }
    d_.rules.push_back(r);
  }
}

// A screw cap's slide is held by its thread until the cap has been unscrewed (ScrewThreads.h).
void DescriptionReader::readThreads(const Json& j) {
  const double turns = rd_.num(j, "thread_turns", "(document)", kThreadTurns);
  if (!(turns >= 0)) rd_.fail("thread_turns", "must not be negative (0: the slides are free)");
  if (turns == 0) return;
  for (const auto& t : screwThreads(*d_.external, d_.links, d_.rules))
    d_.rules.push_back(threadLock(t, d_.links, turns));
}

void DescriptionReader::readLinks(const Json& j) {
  if (!j.contains("links") || !j["links"].is_array() || j["links"].empty())
    rd_.fail("links", "expected a non-empty array");
  for (std::size_t i = 0; i < j["links"].size(); ++i) {
    const Json& lj = j["links"][i];
    const std::string field = "links[" + std::to_string(i) + "]";
    checkKnownFields(rd_, lj, field, {"name", "mass", "shapes", "joint"});
    LinkSpec l;
    l.name = rd_.str(lj, "name", field);
    if (!names_.insert(l.name).second) rd_.fail(field + ".name", "link '" + l.name + "' is declared twice");
    l.mass = rd_.num(lj, "mass", field, 0.05);
    if (!(l.mass > 0)) rd_.fail(field + ".mass", "must be positive");
    if (lj.contains("shapes")) {
      for (std::size_t k = 0; k < lj["shapes"].size(); ++k) {
        const Json& sj = lj["shapes"][k];
        const std::string sf = field + ".shapes[" + std::to_string(k) + "]";
        if (sj.contains("when") && rd_.num(sj["when"], sf + ".when") == 0) continue; // another shape family
        const double repeat = sj.contains("repeat") ? rd_.num(sj["repeat"], sf + ".repeat") : 1;
        if (!(repeat >= 0 && repeat <= 1000) || repeat != std::floor(repeat))
          rd_.fail(sf + ".repeat", "must be a whole number from 0 to 1000");
        const int count = int(repeat);
        for (int r = 0; r < count; ++r) {
          ctx_.set("i", r);
          l.shapes.push_back(readShape(sj, sf));
        }
      }
    }
    if (i == 0) {
      if (lj.contains("joint")) rd_.fail(field + ".joint", "the first link is the object's base and has no joint");
    } else {
      if (!lj.contains("joint")) rd_.fail(field + ".joint", "missing: every link after the first needs a joint");
      const Json& jj = lj["joint"];
      const std::string jf = field + ".joint";
      checkKnownFields(rd_, jj, jf, {"name", "type", "parent", "xyz", "rpy", "axis", "lower", "upper"});
      l.joint = rd_.str(jj, "name", jf);
      if (!joints_.insert(l.joint).second) rd_.fail(jf + ".name", "joint '" + l.joint + "' is declared twice");
      l.jointType = rd_.str(jj, "type", jf);
      if (l.jointType != "revolute" && l.jointType != "prismatic" && l.jointType != "fixed")
        rd_.fail(jf + ".type", "'" + l.jointType + "' is not revolute, prismatic or fixed");
      l.parent = rd_.str(jj, "parent", jf);
      if (!names_.count(l.parent) || l.parent == l.name)
        rd_.fail(jf + ".parent", "'" + l.parent + "' is not a link declared before");
      l.jointXyz = rd_.vec3(jj, "xyz", jf, Eigen::Vector3d::Zero());
      l.jointRpy = rd_.vec3(jj, "rpy", jf, Eigen::Vector3d::Zero());
      l.axis = rd_.vec3(jj, "axis", jf, Eigen::Vector3d::UnitZ());
      if (l.axis.norm() < 1e-9) rd_.fail(jf + ".axis", "must not be zero");
      l.axis.normalize();
      if (l.jointType != "fixed") {
        if (!jj.contains("lower") || !jj.contains("upper")) rd_.fail(jf, "a movable joint needs 'lower' and 'upper'");
        l.lower = rd_.num(jj["lower"], jf + ".lower");
        l.upper = rd_.num(jj["upper"], jf + ".upper");
        if (!(l.lower < l.upper))
          rd_.fail(jf, "limits must satisfy lower < upper (got " + std::to_string(l.lower) + ", " +
                           std::to_string(l.upper) + ")");
      }
    }
    d_.links.push_back(std::move(l));
  }
}

void DescriptionReader::readUrdf(const Json& j) {
  if (j.contains("links")) rd_.fail("urdf", "give the object's links or a URDF file, not both");
  if (rd_.source().rfind(":/", 0) == 0) rd_.fail("urdf", "only an object file on disk can name a URDF file");
  const std::string objectDir = QFileInfo(QString::fromStdString(rd_.source())).absolutePath().toStdString();
  std::string path = QDir(QString::fromStdString(objectDir))
                         .filePath(QString::fromStdString(rd_.str(j, "urdf", "(document)")))
                         .toStdString();
  try { // the model, like its meshes, is one of the object's own files
    if (pathExists(path)) path = pathInsideFolder(path, objectDir, "the URDF file");
    d_.externalUrdf = readRegularFile(path, kMaxTextFileBytes, "a URDF file", "object");
  } catch (const Error& e) {
    rd_.fail("urdf", e.what());
  }
  d_.meshDir = QFileInfo(QString::fromStdString(path)).absolutePath().toStdString();
  const double scale = rd_.num(j, "scale", "(document)", 1.0);
  if (!(scale > 0)) rd_.fail("scale", "must be positive");
  const double linkMass = rd_.num(j, "link_mass", "(document)", 0.0); // 0: from the volume
  if (j.contains("link_mass") && !(linkMass > 0)) rd_.fail("link_mass", "must be positive");
  const double density = rd_.num(j, "density", "(document)", kDefaultDensity);
  if (!(density > 0)) rd_.fail("density", "must be positive");
  std::map<std::string, double> masses;
  if (j.contains("masses")) {
    if (!j["masses"].is_object()) rd_.fail("masses", "expected an object of link: mass");
    for (const auto& [link, v] : j["masses"].items()) {
      masses[link] = rd_.num(v, "masses." + link);
      if (!(masses[link] > 0)) rd_.fail("masses." + link, "must be positive");
    }
  }
  try {
    d_.external = World::parseUrdf(withCompleteJointLimits(d_.externalUrdf), path);
    scaleModel(*d_.external, scale);
    fillMissingInertia(*d_.external, d_.meshDir, [&](const std::string& link, double volume) {
      auto it = masses.find(link);
      if (it != masses.end()) return it->second;
      return linkMass > 0 ? linkMass : std::max(kMassFloor, density * volume);
    });
  } catch (const Error& e) {
    rd_.fail("urdf", e.what());
  }
  for (const auto& [link, m] : masses)
    if (!d_.external->getLink(link)) rd_.fail("masses." + link, "the URDF has no link '" + link + "'");

  // The links in the order the world builds them: every parent before its children.
  std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& link) {
    LinkSpec l;
    l.name = link->name;
    names_.insert(l.name);
    if (const auto& jt = link->parent_joint) {
      l.joint = jt->name;
      joints_.insert(l.joint);
      l.parent = link->getParent()->name;
      const std::string jf = "urdf: joint '" + jt->name + "'";
      switch (jt->type) {
      case urdf::Joint::REVOLUTE: l.jointType = "revolute"; break;
      case urdf::Joint::PRISMATIC: l.jointType = "prismatic"; break;
      case urdf::Joint::CONTINUOUS: l.jointType = "continuous"; break;
      case urdf::Joint::FIXED: l.jointType = "fixed"; break;
      default: rd_.fail(jf, "floating and planar joints are not simulated (revolute, continuous, prismatic, fixed)");
      }
      if (l.jointType == "continuous") {
        l.lower = -kFreeTurn;
        l.upper = kFreeTurn;
      } else if (l.jointType != "fixed") {
        l.lower = jt->limits->lower;
        l.upper = jt->limits->upper;
        if (!(l.lower < l.upper))
          rd_.fail(jf, "limits [" + std::to_string(l.lower) + ", " + std::to_string(l.upper) +
                           "] must be ordered (lower < upper); give them in the sidecar's 'limits'");
      }
      if (l.jointType != "fixed") {
        const double norm = std::sqrt(jt->axis.x * jt->axis.x + jt->axis.y * jt->axis.y + jt->axis.z * jt->axis.z);
        if (!(norm > 1e-9) || !std::isfinite(norm)) rd_.fail(jf, "the joint axis must be a finite, non-zero vector");
      }
    }
    d_.links.push_back(std::move(l));
    for (const auto& c : link->child_links) visit(c);
  };
  if (!d_.external->getRoot()) rd_.fail("urdf", "the URDF has no root link");
  visit(d_.external->getRoot());
  applyJointOverrides(rd_, j, d_.links);

  // On the table unless the file says where the model's origin goes: the lowest point at
  // pose.xyz's height, the footprint centred on it.
  const std::string placement = rd_.str(j, "placement", "(document)", "table");
  if (placement != "table" && placement != "origin")
    rd_.fail("placement", "'" + placement + "' is not 'table' (on the table from its bounds) or 'origin'");
  const auto poses = linkPosesAtStart(*d_.external, d_.links);
  try {
    Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
    turned.linear() = d_.pose.linear();
    const Eigen::AlignedBox3d box = modelBounds(*d_.external, d_.meshDir, poses, turned);
    if (placement == "table" && !box.isEmpty()) {
      const std::set<std::string> moving = movingLinks(d_.links);
      const Eigen::AlignedBox3d parts = modelBounds(*d_.external, d_.meshDir, poses, turned, &moving);
      d_.standsUp = standingHeight(box.min().z(), parts.isEmpty() ? INFINITY : parts.min().z());
      d_.pose.translation() -= Eigen::Vector3d(box.center().x(), box.center().y(), box.min().z() - d_.standsUp);
    }
    d_.worldBounds = box.isEmpty() ? box : box.translated(d_.pose.translation());
  } catch (const Error& e) {
    rd_.fail("urdf", e.what());
  }
  applyJointDynamics(rd_, j, *d_.external, d_.links,
                     [&](const std::string& joint) { return gravityLoad(*d_.external, joint, poses, d_.pose); });
}

Shape DescriptionReader::readShape(const Json& sj, const std::string& sf) {
  checkKnownFields(rd_, sj, sf, {"box", "cylinder", "sphere", "xyz", "rpy", "rgb", "collide", "when", "repeat"});
  Shape s;
  if (sj.contains("box")) {
    s.kind = Shape::Kind::Box;
    s.size = rd_.vec3(sj, "box", sf, Eigen::Vector3d::Zero());
  } else if (sj.contains("cylinder")) {
    s.kind = Shape::Kind::Cylinder;
    const Json& c = sj["cylinder"];
    s.size = Eigen::Vector3d(rd_.num(c, "radius", sf + ".cylinder", 0.0), rd_.num(c, "length", sf + ".cylinder", 0.0),
                             0);
  } else if (sj.contains("sphere")) {
    s.kind = Shape::Kind::Sphere;
    s.size = Eigen::Vector3d(rd_.num(sj["sphere"], sf + ".sphere"), 0, 0);
  } else {
    rd_.fail(sf, "a shape is a 'box', a 'cylinder' or a 'sphere'");
  }
  if ((s.kind == Shape::Kind::Box && s.size.minCoeff() <= 0) ||
      (s.kind != Shape::Kind::Box && (s.size.x() <= 0 || (s.kind == Shape::Kind::Cylinder && s.size.y() <= 0))))
    rd_.fail(sf, "shape dimensions must be positive");
  s.xyz = rd_.vec3(sj, "xyz", sf, Eigen::Vector3d::Zero());
  s.rpy = rd_.vec3(sj, "rpy", sf, Eigen::Vector3d::Zero());
  s.rgb = rd_.vec3(sj, "rgb", sf, s.rgb).cwiseMax(Eigen::Vector3d::Zero()).cwiseMin(Eigen::Vector3d::Ones());
  s.collide = sj.value("collide", true);
  return s;
}

} // namespace

ObjectDescription readObjectDescription(const std::string& text, const ObjectReader& rd) {
  ObjectDescription d;
  DescriptionReader(rd, d).read(text);
  return d;
}

} // namespace adarpg::sim
