#include "objects/DeclaredObject.h"
#include "common/FileRead.h"
#include "common/JsonRead.h"
#include "common/Error.h"
#include "objects/Expression.h"
#include "physics/MeshFile.h"
#include "physics/UrdfGeometry.h"
#include "physics/World.h"

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <nlohmann/json.hpp>
#include <urdf_model/model.h>

#include <algorithm>
#include <functional>
#include <cmath>
#include <set>
#include <sstream>

namespace adarpg::sim {

using Json = nlohmann::ordered_json;

std::string embeddedObjectFile(const std::string& task) {
  QFile f(QString::fromStdString(":/objects/" + task + ".json"));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll().toStdString();
}

std::string readObjectFile(const std::string& path) {
  return readRegularFile(path, kMaxJsonFileBytes, "an object file", "object");
}

namespace {

/// Reads values out of the description, naming the field of every problem.
class Reader {
public:
  Reader(std::string source, ExpressionContext& ctx) : source_(std::move(source)), ctx_(ctx) {}

  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw Error("object", source_ + ": " + field + ": " + why);
  }
  double num(const Json& j, const std::string& field) const {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
      try {
        return ctx_.eval(j.get<std::string>());
      } catch (const Error& e) {
        fail(field, e.what());
      }
    }
    fail(field, "expected a number or an expression string");
  }
  double num(const Json& obj, const char* key, const std::string& field, double fallback) const {
    return obj.contains(key) ? num(obj[key], field + "." + key) : fallback;
  }
  Eigen::Vector3d vec3(const Json& obj, const char* key, const std::string& field, const Eigen::Vector3d& fallback) const {
    if (!obj.contains(key)) return fallback;
    const Json& a = obj[key];
    if (!a.is_array() || a.size() != 3) fail(field + "." + key, "expected an array of three values");
    return {num(a[0], field + "." + key + "[0]"), num(a[1], field + "." + key + "[1]"), num(a[2], field + "." + key + "[2]")};
  }
  std::string str(const Json& obj, const char* key, const std::string& field) const {
    if (!obj.contains(key) || !obj[key].is_string()) fail(field + "." + key, "expected a string");
    return obj[key].get<std::string>();
  }
  std::string str(const Json& obj, const char* key, const std::string& field, const std::string& fallback) const {
    return obj.contains(key) ? str(obj, key, field) : fallback;
  }
  /// Evaluates a condition at run time; a broken rule is reported once, then reads false.
  bool holds(const std::string& expr) const { return ctx_.eval(expr) != 0; }

private:
  std::string source_;
  ExpressionContext& ctx_;
};

struct Shape {
  std::string kind; // box, cylinder, sphere
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero(), rgb{0.7, 0.7, 0.7};
  bool collide = true;
};

/// Unit axis of a surface name such as "+z"; zero when the name is not one.
Eigen::Vector3d surfaceAxis(const std::string& name) {
  if (name.size() != 2 || (name[0] != '+' && name[0] != '-')) return Eigen::Vector3d::Zero();
  const int axis = name[1] == 'x' ? 0 : name[1] == 'y' ? 1 : name[1] == 'z' ? 2 : -1;
  if (axis < 0) return Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[axis] = name[0] == '+' ? 1 : -1;
  return v;
}

struct LinkSpec {
  std::string name;
  double mass = 0.05;
  std::vector<Shape> shapes;
  // joint to the parent (none for the root)
  std::string joint, jointType, parent;
  Eigen::Vector3d jointXyz = Eigen::Vector3d::Zero(), jointRpy = Eigen::Vector3d::Zero(), axis{0, 0, 1};
  double lower = 0, upper = 0;
};

/// Range given to a continuous joint: free for any turn a policy can make.
constexpr double kFreeTurn = 1e4;

struct Rule {
  std::string type;   // lock, friction, spring, set
  std::string joint;  // lock, friction, spring
  std::string when;   // lock: holds while true; set: applies when true
  std::string name;   // set: state variable
  double value = 0;   // set: new value; friction: force; spring: stiffness
  double rest = 0;    // spring
  bool latch = false; // lock: once released, stays released
  bool released = false;
};

std::string xyzText(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(9);
  s << v.x() << ' ' << v.y() << ' ' << v.z();
  return s.str();
}

/// Bounding box of a link's colliding shapes in the link frame.
Eigen::AlignedBox3d collidingBounds(const LinkSpec& l) {
  Eigen::AlignedBox3d box;
  for (const auto& s : l.shapes) {
    if (!s.collide) continue;
    Eigen::Vector3d half = s.kind == "box" ? Eigen::Vector3d(s.size / 2)
                          : s.kind == "cylinder" ? Eigen::Vector3d(s.size.x(), s.size.x(), s.size.y() / 2)
                                                 : Eigen::Vector3d::Constant(s.size.x());
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(s.rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(s.rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(s.rpy.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
    const Eigen::Vector3d ext = R.cwiseAbs() * half;
    box.extend(Eigen::Vector3d(s.xyz - ext));
    box.extend(Eigen::Vector3d(s.xyz + ext));
  }
  return box;
}

/// Mass properties from the shapes: those of their bounding box.
void massProperties(const LinkSpec& l, Eigen::Vector3d& com, Eigen::Vector3d& inertia) {
  boxInertia(collidingBounds(l), l.mass, com, inertia);
}

} // namespace

struct DeclaredObject::Impl {
  World& world;
  std::string source;
  ExpressionContext ctx;
  Reader rd;
  std::string task, instruction, urdf;
  std::vector<LinkSpec> links; ///< from the file's links, or (without shapes) from its URDF
  std::shared_ptr<urdf::ModelInterface> external; ///< the model a sidecar file names
  std::string meshDir;                            ///< where that model's meshes are
  std::vector<FunctionalPart> parts;
  std::vector<Rule> rules;
  std::vector<std::string> stateNames;
  std::vector<std::string> hidden; ///< parameters that make up the hidden mechanism
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d lookAt = Eigen::Vector3d::Zero();
  Eigen::Vector3d cameraOffset = Eigen::Vector3d::Zero();
  Json success;
  Body* body = nullptr;
  std::map<std::string, int> jointLink; // movable joint -> multibody link
  std::map<std::string, std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> frictions;
  std::map<std::string, std::pair<double, double>> range; // joint -> declared limits
  std::map<std::string, bool> isLocked;
  std::string ruleError;

  Impl(World& w, std::string src, std::uint64_t seed)
      : world(w), source(std::move(src)), ctx(seed * 0x9E3779B97F4A7C15ull + 1), rd(source, ctx) {}

  void parse(const std::string& text);
  void readLinks(const Json& j, std::set<std::string>& names, std::set<std::string>& joints);
  void readUrdf(const Json& j, std::set<std::string>& names, std::set<std::string>& joints);
  Shape readShape(const Json& j, const std::string& field);
  void buildUrdf();
  void installMechanism();
  void updateJointVariables();
  void applyRules();
  void projectOntoLimits();
  /// Bounding box of a link's visual shapes in its frame.
  Eigen::AlignedBox3d partBox(const std::string& link) const;
  std::map<std::string, Eigen::AlignedBox3d> partBoxes; ///< of every declared part, built once
};

Eigen::AlignedBox3d DeclaredObject::Impl::partBox(const std::string& link) const {
  Eigen::AlignedBox3d box;
  const std::int32_t id = body->visualIds[std::size_t(body->link(link) + 1)];
  if (id < 0) return box;
  for (const auto& s : world.visuals()[std::size_t(id)].shapes) box.extend(boundsInLink(s));
  return box;
}

void DeclaredObject::Impl::parse(const std::string& text) {
  Json j;
  try {
    j = parseJson<Json>(text);
  } catch (const Json::parse_error& e) {
    rd.fail("(document)", std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) rd.fail("(document)", "expected a JSON object");
  task = rd.str(j, "task", "(document)");
  instruction = rd.str(j, "instruction", "(document)");

  if (j.contains("parameters")) {
    if (!j["parameters"].is_object()) rd.fail("parameters", "expected an object of name: expression");
    for (const auto& [name, v] : j["parameters"].items()) ctx.set(name, rd.num(v, "parameters." + name));
  }
  if (j.contains("state")) { // mechanism variables the rules may change
    for (const auto& [name, v] : j["state"].items()) {
      ctx.set(name, rd.num(v, "state." + name));
      stateNames.push_back(name);
    }
  }
  if (j.contains("hidden"))
    for (const auto& h : j["hidden"]) {
      if (!h.is_string() || !ctx.has(h.get<std::string>())) rd.fail("hidden", "names must be declared parameters");
      hidden.push_back(h.get<std::string>());
    }
  if (j.contains("pose") && !j["pose"].is_object()) rd.fail("pose", "expected an object with 'xyz' and 'yaw'");
  const Json& place = j.contains("pose") ? j["pose"] : Json::object();
  pose.translation() = rd.vec3(place, "xyz", "pose", Eigen::Vector3d(0.5, 0, 0));
  pose.linear() = Eigen::AngleAxisd(rd.num(place, "yaw", "pose", 0.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  lookAt = pose * rd.vec3(j, "look_at", "(document)", Eigen::Vector3d(0, 0, 0.1));
  // Above and in front of the object, looking down at about 64 degrees, clear of the arm.
  cameraOffset = rd.vec3(j, "camera", "(document)", Eigen::Vector3d(0.22, 0.10, 0.50));
  if (cameraOffset.norm() < 0.1) rd.fail("camera", "the camera must stand at least 0.1 m from what it looks at");

  std::set<std::string> names, joints;
  if (j.contains("urdf")) readUrdf(j, names, joints);
  else readLinks(j, names, joints);

  static const std::set<std::string> kinds = {"handle", "knob", "cap", "lid", "button", "switch"};
  if (!j.contains("parts") || !j["parts"].is_array() || j["parts"].empty()) rd.fail("parts", "expected a non-empty array");
  for (std::size_t i = 0; i < j["parts"].size(); ++i) {
    const std::string field = "parts[" + std::to_string(i) + "]";
    FunctionalPart p{rd.str(j["parts"][i], "link", field), rd.str(j["parts"][i], "kind", field)};
    if (!names.count(p.link)) rd.fail(field + ".link", "no link named '" + p.link + "'");
    p.surface = rd.str(j["parts"][i], "surface", field, "+z");
    if (surfaceAxis(p.surface).isZero())
      rd.fail(field + ".surface", "'" + p.surface + "' is not one of +x, -x, +y, -y, +z, -z");
    if (!kinds.count(p.kind)) rd.fail(field + ".kind", "unknown part kind '" + p.kind + "' (handle, knob, cap, lid, button, switch)");
    parts.push_back(p);
  }

  if (j.contains("mechanism")) {
    for (std::size_t i = 0; i < j["mechanism"].size(); ++i) {
      const Json& mj = j["mechanism"][i];
      const std::string field = "mechanism[" + std::to_string(i) + "]";
      Rule r;
      r.type = rd.str(mj, "type", field);
      if (r.type == "lock" || r.type == "friction" || r.type == "spring") {
        r.joint = rd.str(mj, "joint", field);
        if (!joints.count(r.joint)) rd.fail(field + ".joint", "no joint named '" + r.joint + "'");
        if (std::none_of(links.begin(), links.end(), [&](const LinkSpec& l) { return l.joint == r.joint && l.jointType != "fixed"; }))
          rd.fail(field + ".joint", "joint '" + r.joint + "' is fixed: a " + r.type + " acts on a movable joint");
      }
      if (r.type == "lock") {
        r.when = rd.str(mj, "while", field);
        r.latch = mj.value("latch", false);
      } else if (r.type == "friction") {
        r.value = rd.num(mj, "force", field, 0.0);
        if (r.value < 0) rd.fail(field + ".force", "must not be negative");
      } else if (r.type == "spring") {
        r.value = rd.num(mj, "stiffness", field, 0.0);
        r.rest = rd.num(mj, "rest", field, 0.0);
      } else if (r.type == "set") {
        r.name = rd.str(mj, "name", field);
        if (!ctx.has(r.name)) rd.fail(field + ".name", "'" + r.name + "' is not a declared state variable");
        r.when = rd.str(mj, "when", field);
        r.value = rd.num(mj, "value", field, 0.0);
      } else {
        rd.fail(field + ".type", "unknown rule '" + r.type + "' (lock, friction, spring, set)");
      }
      rules.push_back(r);
    }
  }
  if (!j.contains("success") || !j["success"].is_object()) rd.fail("success", "expected an object with 'when', 'value', 'threshold', 'quantity'");
  success = j["success"];
  rd.str(success, "when", "success");
}

void DeclaredObject::Impl::readLinks(const Json& j, std::set<std::string>& names, std::set<std::string>& joints) {
  if (!j.contains("links") || !j["links"].is_array() || j["links"].empty()) rd.fail("links", "expected a non-empty array");
  for (std::size_t i = 0; i < j["links"].size(); ++i) {
    const Json& lj = j["links"][i];
    const std::string field = "links[" + std::to_string(i) + "]";
    LinkSpec l;
    l.name = rd.str(lj, "name", field);
    if (!names.insert(l.name).second) rd.fail(field + ".name", "link '" + l.name + "' is declared twice");
    l.mass = rd.num(lj, "mass", field, 0.05);
    if (!(l.mass > 0)) rd.fail(field + ".mass", "must be positive");
    if (lj.contains("shapes")) {
      for (std::size_t k = 0; k < lj["shapes"].size(); ++k) {
        const Json& sj = lj["shapes"][k];
        const std::string sf = field + ".shapes[" + std::to_string(k) + "]";
        if (sj.contains("when") && rd.num(sj["when"], sf + ".when") == 0) continue; // another shape family
        const double repeat = sj.contains("repeat") ? rd.num(sj["repeat"], sf + ".repeat") : 1;
        if (!(repeat >= 0 && repeat <= 1000) || repeat != std::floor(repeat))
          rd.fail(sf + ".repeat", "must be a whole number from 0 to 1000");
        const int count = int(repeat);
        for (int r = 0; r < count; ++r) {
          ctx.set("i", r);
          l.shapes.push_back(readShape(sj, sf));
        }
      }
    }
    if (i == 0) {
      if (lj.contains("joint")) rd.fail(field + ".joint", "the first link is the object's base and has no joint");
    } else {
      if (!lj.contains("joint")) rd.fail(field + ".joint", "missing: every link after the first needs a joint");
      const Json& jj = lj["joint"];
      const std::string jf = field + ".joint";
      l.joint = rd.str(jj, "name", jf);
      if (!joints.insert(l.joint).second) rd.fail(jf + ".name", "joint '" + l.joint + "' is declared twice");
      l.jointType = rd.str(jj, "type", jf);
      if (l.jointType != "revolute" && l.jointType != "prismatic" && l.jointType != "fixed")
        rd.fail(jf + ".type", "'" + l.jointType + "' is not revolute, prismatic or fixed");
      l.parent = rd.str(jj, "parent", jf);
      if (!names.count(l.parent) || l.parent == l.name) rd.fail(jf + ".parent", "'" + l.parent + "' is not a link declared before");
      l.jointXyz = rd.vec3(jj, "xyz", jf, Eigen::Vector3d::Zero());
      l.jointRpy = rd.vec3(jj, "rpy", jf, Eigen::Vector3d::Zero());
      l.axis = rd.vec3(jj, "axis", jf, Eigen::Vector3d::UnitZ());
      if (l.axis.norm() < 1e-9) rd.fail(jf + ".axis", "must not be zero");
      l.axis.normalize();
      if (l.jointType != "fixed") {
        if (!jj.contains("lower") || !jj.contains("upper")) rd.fail(jf, "a movable joint needs 'lower' and 'upper'");
        l.lower = rd.num(jj["lower"], jf + ".lower");
        l.upper = rd.num(jj["upper"], jf + ".upper");
        if (!(l.lower <= 0 && 0 <= l.upper) || !(l.lower < l.upper))
          rd.fail(jf, "limits must satisfy lower <= 0 <= upper and lower < upper (got " + std::to_string(l.lower) +
                          ", " + std::to_string(l.upper) + "); objects start at 0, closed");
      }
    }
    links.push_back(std::move(l));
  }
}

void DeclaredObject::Impl::readUrdf(const Json& j, std::set<std::string>& names, std::set<std::string>& joints) {
  if (j.contains("links")) rd.fail("urdf", "give the object's links or a URDF file, not both");
  if (source.rfind(":/", 0) == 0) rd.fail("urdf", "only an object file on disk can name a URDF file");
  const std::string objectDir = QFileInfo(QString::fromStdString(source)).absolutePath().toStdString();
  std::string path = QDir(QString::fromStdString(objectDir)).filePath(QString::fromStdString(rd.str(j, "urdf", "(document)"))).toStdString();
  try { // the model, like its meshes, is one of the object's own files
    if (pathExists(path)) path = pathInsideFolder(path, objectDir, "the URDF file");
    urdf = readRegularFile(path, kMaxTextFileBytes, "a URDF file", "object");
  } catch (const Error& e) {
    rd.fail("urdf", e.what());
  }
  meshDir = QFileInfo(QString::fromStdString(path)).absolutePath().toStdString();
  const double scale = rd.num(j, "scale", "(document)", 1.0);
  if (!(scale > 0)) rd.fail("scale", "must be positive");
  const double linkMass = rd.num(j, "link_mass", "(document)", 0.5);
  if (!(linkMass > 0)) rd.fail("link_mass", "must be positive");
  std::map<std::string, double> masses;
  if (j.contains("masses")) {
    if (!j["masses"].is_object()) rd.fail("masses", "expected an object of link: mass");
    for (const auto& [link, v] : j["masses"].items()) {
      masses[link] = rd.num(v, "masses." + link);
      if (!(masses[link] > 0)) rd.fail("masses." + link, "must be positive");
    }
  }
  try {
    external = World::parseUrdf(withCompleteJointLimits(urdf), path);
    scaleModel(*external, scale);
    fillMissingInertia(*external, meshDir, [&](const std::string& link) {
      auto it = masses.find(link);
      return it != masses.end() ? it->second : linkMass;
    });
  } catch (const Error& e) {
    rd.fail("urdf", e.what());
  }
  for (const auto& [link, m] : masses)
    if (!external->getLink(link)) rd.fail("masses." + link, "the URDF has no link '" + link + "'");

  // The links in the order the world builds them: every parent before its children.
  std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& link) {
    LinkSpec l;
    l.name = link->name;
    names.insert(l.name);
    if (const auto& jt = link->parent_joint) {
      l.joint = jt->name;
      joints.insert(l.joint);
      l.parent = link->getParent()->name;
      const std::string jf = "urdf: joint '" + jt->name + "'";
      switch (jt->type) {
      case urdf::Joint::REVOLUTE: l.jointType = "revolute"; break;
      case urdf::Joint::PRISMATIC: l.jointType = "prismatic"; break;
      case urdf::Joint::CONTINUOUS: l.jointType = "continuous"; break;
      case urdf::Joint::FIXED: l.jointType = "fixed"; break;
      default: rd.fail(jf, "floating and planar joints are not simulated (revolute, continuous, prismatic, fixed)");
      }
      if (l.jointType == "continuous") {
        l.lower = -kFreeTurn;
        l.upper = kFreeTurn;
      } else if (l.jointType != "fixed") {
        l.lower = jt->limits->lower;
        l.upper = jt->limits->upper;
        if (!(l.lower <= 0 && 0 <= l.upper) || !(l.lower < l.upper))
          rd.fail(jf, "limits [" + std::to_string(l.lower) + ", " + std::to_string(l.upper) +
                          "] must contain 0 and be ordered; objects start at 0, closed");
      }
      if (l.jointType != "fixed") {
        const double norm = std::sqrt(jt->axis.x * jt->axis.x + jt->axis.y * jt->axis.y + jt->axis.z * jt->axis.z);
        if (!(norm > 1e-9) || !std::isfinite(norm)) rd.fail(jf, "the joint axis must be a finite, non-zero vector");
      }
    }
    links.push_back(std::move(l));
    for (const auto& c : link->child_links) visit(c);
  };
  if (!external->getRoot()) rd.fail("urdf", "the URDF has no root link");
  visit(external->getRoot());
}

Shape DeclaredObject::Impl::readShape(const Json& sj, const std::string& sf) {
  Shape s;
  if (sj.contains("box")) {
    s.kind = "box";
    s.size = rd.vec3(sj, "box", sf, Eigen::Vector3d::Zero());
  } else if (sj.contains("cylinder")) {
    s.kind = "cylinder";
    const Json& c = sj["cylinder"];
    s.size = Eigen::Vector3d(rd.num(c, "radius", sf + ".cylinder", 0.0), rd.num(c, "length", sf + ".cylinder", 0.0), 0);
  } else if (sj.contains("sphere")) {
    s.kind = "sphere";
    s.size = Eigen::Vector3d(rd.num(sj["sphere"], sf + ".sphere"), 0, 0);
  } else {
    rd.fail(sf, "a shape is a 'box', a 'cylinder' or a 'sphere'");
  }
  if ((s.kind == "box" && s.size.minCoeff() <= 0) || (s.kind != "box" && (s.size.x() <= 0 || (s.kind == "cylinder" && s.size.y() <= 0))))
    rd.fail(sf, "shape dimensions must be positive");
  s.xyz = rd.vec3(sj, "xyz", sf, Eigen::Vector3d::Zero());
  s.rpy = rd.vec3(sj, "rpy", sf, Eigen::Vector3d::Zero());
  s.rgb = rd.vec3(sj, "rgb", sf, s.rgb).cwiseMax(Eigen::Vector3d::Zero()).cwiseMin(Eigen::Vector3d::Ones());
  s.collide = sj.value("collide", true);
  return s;
}

void DeclaredObject::Impl::buildUrdf() {
  std::ostringstream u;
  u.precision(9);
  u << "<robot name=\"" << task << "\">\n";
  for (const auto& l : links) {
    Eigen::Vector3d com, inertia;
    massProperties(l, com, inertia);
    u << " <link name=\"" << l.name << "\">\n  <inertial><origin xyz=\"" << xyzText(com) << "\"/><mass value=\"" << l.mass
      << "\"/><inertia ixx=\"" << inertia.x() << "\" iyy=\"" << inertia.y() << "\" izz=\"" << inertia.z()
      << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n";
    int k = 0;
    for (const auto& s : l.shapes) {
      std::ostringstream g;
      g.precision(9);
      if (s.kind == "box") g << "<box size=\"" << xyzText(s.size) << "\"/>";
      else if (s.kind == "cylinder") g << "<cylinder radius=\"" << s.size.x() << "\" length=\"" << s.size.y() << "\"/>";
      else g << "<sphere radius=\"" << s.size.x() << "\"/>";
      const std::string origin = "<origin xyz=\"" + xyzText(s.xyz) + "\" rpy=\"" + xyzText(s.rpy) + "\"/>";
      u << "  <visual>" << origin << "<geometry>" << g.str() << "</geometry><material name=\"" << l.name << "_" << k
        << "\"><color rgba=\"" << xyzText(s.rgb) << " 1\"/></material></visual>\n";
      if (s.collide) u << "  <collision>" << origin << "<geometry>" << g.str() << "</geometry></collision>\n";
      ++k;
    }
    u << " </link>\n";
    if (!l.joint.empty()) {
      u << " <joint name=\"" << l.joint << "\" type=\"" << l.jointType << "\"><origin xyz=\"" << xyzText(l.jointXyz)
        << "\" rpy=\"" << xyzText(l.jointRpy) << "\"/><parent link=\"" << l.parent << "\"/><child link=\"" << l.name
        << "\"/><axis xyz=\"" << xyzText(l.axis) << "\"/>";
      if (l.jointType != "fixed")
        u << "<limit lower=\"" << l.lower << "\" upper=\"" << l.upper << "\" effort=\"50\" velocity=\"5\"/>";
      u << "</joint>\n";
    }
  }
  u << "</robot>\n";
  urdf = u.str();
}

void DeclaredObject::Impl::updateJointVariables() {
  for (const auto& [name, link] : jointLink) ctx.set(name, body->mb->getJointPos(link));
}

void DeclaredObject::Impl::installMechanism() {
  btMultiBody* mb = body->mb;
  for (const auto& l : links) {
    if (l.joint.empty() || l.jointType == "fixed") continue;
    const int link = body->joint(l.joint);
    jointLink[l.joint] = link;
    range[l.joint] = {l.lower, l.upper};
    // Limits in Bullet are soft constraints: give them a large impulse budget.
    auto c = std::make_unique<btMultiBodyJointLimitConstraint>(mb, link, btScalar(l.lower), btScalar(l.upper));
    c->setMaxAppliedImpulse(btScalar(500 * World::kTimeStep));
    world.addConstraint(c.get());
    limits[l.joint] = std::move(c);
    isLocked[l.joint] = false;
  }
  for (const auto& r : rules)
    if (r.type == "friction") { // a velocity motor with a bounded impulse acts as Coulomb friction
      auto m = std::make_unique<btMultiBodyJointMotor>(mb, jointLink.at(r.joint), 0, btScalar(r.value * World::kTimeStep));
      world.addConstraint(m.get());
      frictions.push_back(std::move(m));
    }
  updateJointVariables();
  applyRules();
  world.addPreStepHook([this] {
    for (const auto& r : rules)
      if (r.type == "spring") {
        const int link = jointLink.at(r.joint);
        body->mb->addJointTorque(link, btScalar(-r.value * (body->mb->getJointPos(link) - r.rest)));
      }
  });
  world.addPostStepHook([this] {
    projectOntoLimits();
    updateJointVariables();
    applyRules();
  });
}

/// Bullet's joint-limit rows stop motion into a limit but never correct a violation, so a
/// sustained push (an arm leaning on an end stop or a lock) lets a joint creep through it.
/// A joint found past its bound is put back on it, at rest.
void DeclaredObject::Impl::projectOntoLimits() {
  constexpr double kSlack = 0.002;
  for (const auto& [name, c] : limits) {
    const int link = jointLink.at(name);
    const double q = body->mb->getJointPos(link);
    const double lo = c->getLowerBound(), hi = c->getUpperBound();
    if (q < lo - kSlack || q > hi + kSlack) {
      body->mb->setJointPos(link, btScalar(std::clamp(q, lo, hi)));
      body->mb->setJointVel(link, 0);
    }
  }
}

void DeclaredObject::Impl::applyRules() {
  try {
    for (auto& r : rules) {
      if (r.type == "set") {
        if (rd.holds(r.when)) ctx.set(r.name, r.value);
      } else if (r.type == "lock") {
        bool hold = !r.released && rd.holds(r.when);
        if (!hold && r.latch) r.released = true;
        auto& c = *limits.at(r.joint);
        const auto [lo, hi] = range.at(r.joint);
        // A lock closes the joint at its start position; released, the declared limits return.
        c.setLowerBound(btScalar(hold ? 0.0 : lo));
        c.setUpperBound(btScalar(hold ? 0.0 : hi));
        isLocked[r.joint] = hold;
      }
    }
  } catch (const Error& e) {
    if (ruleError.empty()) ruleError = e.what(); // reported in the verdict; the world keeps running
  }
}

DeclaredObject::DeclaredObject(World& world, const std::string& json, const std::string& source, std::uint64_t seed)
    : d(std::make_unique<Impl>(world, source, seed)) {
  try {
    d->parse(json);
  } catch (const Json::exception& e) { // a field of another type than the reader checked for
    throw Error("object", source + ": a field has the wrong type (an array, object or boolean expected): " + e.what());
  }
  std::shared_ptr<urdf::ModelInterface> model = d->external;
  if (!model) {
    d->buildUrdf();
    model = World::parseUrdf(d->urdf, source);
  }
  try {
    d->body = &world.addUrdf(d->task, *model, d->pose, true, kGroupObject, d->meshDir);
  } catch (const Error& e) {
    throw Error("object", source + ": " + (d->external ? "urdf: " : "links: ") + e.what());
  }
  for (std::size_t i = 0; i < d->parts.size(); ++i)
    if ((d->partBoxes[d->parts[i].link] = d->partBox(d->parts[i].link)).isEmpty())
      throw Error("object", source + ": parts[" + std::to_string(i) + "].link: link '" + d->parts[i].link +
                                "' has no visual geometry to see or annotate");
  d->installMechanism();
  if (!d->ruleError.empty()) throw Error("object", source + ": mechanism: " + d->ruleError);
  try {
    judge(); // a success check that cannot be evaluated is a broken file, not a failed episode
  } catch (const Error& e) {
    throw Error("object", source + ": success: " + e.what());
  }
}

DeclaredObject::~DeclaredObject() {
  for (auto& [n, c] : d->limits) d->world.removeConstraint(c.get());
  for (auto& m : d->frictions) d->world.removeConstraint(m.get());
}

std::string DeclaredObject::task() const { return d->task; }
std::string DeclaredObject::instruction() const { return d->instruction; }
std::vector<FunctionalPart> DeclaredObject::parts() const { return d->parts; }

PartGeometry DeclaredObject::partGeometry(const std::string& link) const {
  for (const auto& p : d->parts) {
    if (p.link != link) continue;
    PartGeometry g;
    g.T_world_link = d->world.linkPose(*d->body, d->body->link(link));
    g.localBox = d->partBoxes.at(link);
    g.surfaceNormal = surfaceAxis(p.surface);
    return g;
  }
  throw Error("object", d->source + ": '" + link + "' is not a declared part");
}
Eigen::Vector3d DeclaredObject::lookAt() const { return d->lookAt; }
Eigen::Vector3d DeclaredObject::cameraOffset() const { return d->cameraOffset; }
const std::string& DeclaredObject::urdf() const { return d->urdf; }

double DeclaredObject::jointPosition(const std::string& joint) const {
  auto it = d->jointLink.find(joint);
  if (it == d->jointLink.end()) throw Error("object", d->source + ": no movable joint '" + joint + "'");
  return d->body->mb->getJointPos(it->second);
}

double DeclaredObject::value(const std::string& name) const {
  if (!d->ctx.has(name)) throw Error("object", d->source + ": no parameter or state '" + name + "'");
  return d->ctx.get(name);
}

bool DeclaredObject::locked(const std::string& joint) const {
  auto it = d->isLocked.find(joint);
  return it != d->isLocked.end() && it->second;
}

Verdict DeclaredObject::judge() const {
  d->updateJointVariables();
  Verdict v;
  const Json& s = d->success;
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
  for (const auto& name : d->hidden) m << ' ' << name << '=' << d->ctx.get(name);
  if (!d->stateNames.empty()) {
    m << "; state:";
    for (const auto& n : d->stateNames) m << ' ' << n << '=' << d->ctx.get(n);
  }
  m << "; joints:";
  for (const auto& [name, link] : d->jointLink)
    m << ' ' << name << '=' << d->body->mb->getJointPos(link) << (locked(name) ? " (locked)" : "");
  if (!d->ruleError.empty()) m << "; rule error: " << d->ruleError;
  return m.str();
}

} // namespace adarpg::sim
