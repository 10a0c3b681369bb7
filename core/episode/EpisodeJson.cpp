#include "core/episode/EpisodeJson.h"
#include "core/common/JsonRead.h"
#include "core/common/Error.h"
#include "core/skills/SkillApi.h"

#include <nlohmann/json.hpp>

namespace adarpg {
namespace {

using nlohmann::json;

json boxesJson(const std::vector<Box>& boxes) {
  json a = json::array();
  for (const auto& b : boxes)
    a.push_back({{"xyxy", {b.x0, b.y0, b.x1, b.y1}}, {"score", b.score}, {"phrase", b.phrase}});
  return a;
}

json graspJson(const GraspChoice& g) {
  const auto& q = g.pose.orientation;
  return {{"position", {g.pose.position.x(), g.pose.position.y(), g.pose.position.z()}},
          {"orientation_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"point", {g.point.x(), g.point.y(), g.point.z()}},
          {"normal", {g.normal.x(), g.normal.y(), g.normal.z()}},
          {"selected_points", g.selected}};
}

json cameraJson(const Frame& f) {
  json T = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T.push_back(f.T_world_cam.matrix()(r, c));
  return {{"width", f.width}, {"height", f.height}, {"fx", f.K.fx},    {"fy", f.K.fy},
          {"cx", f.K.cx},     {"cy", f.K.cy},       {"T_world_cam", T}};
}

json toJson(const EpisodeRecord& r) {
  json j;
  j["task"] = r.task;
  j["seed"] = r.seed;
  j["instruction"] = r.instruction;
  j["variant"] = toString(r.variant);
  j["success"] = r.success();
  j["judged"] = r.verdict.has_value();
  if (r.verdict)
    j["verdict"] = {{"quantity", r.verdict->quantity},
                    {"value", r.verdict->progress},
                    {"threshold", r.verdict->threshold},
                    {"success", r.verdict->success},
                    {"hidden_mechanism", r.verdict->mechanism}};
  j["backends"] = r.backends;
  j["configuration"] = r.configuration;
  j["inputs"] = r.inputs;
  json stages = json::array();
  for (const auto& t : r.timings) stages.push_back({{"name", toString(t.stage)}, {"ms", t.ms}});
  j["stages"] = stages;
  if (r.frame.width > 0) j["camera"] = cameraJson(r.frame);
  j["description"] = r.description.text;
  j["part_name"] = r.description.partName;
  j["grounding_prompt"] = r.groundingPrompt;
  j["boxes"] = boxesJson(r.boxes);
  j["mask_pixels"] = r.mask.count();
  j["part_points"] = r.cloud.size();
  if (r.grasp) j["grasp"] = graspJson(*r.grasp);
  j["policy_source"] = r.codeSource;
  j["policy_code"] = r.code.code;
  // Which embedded policy a stand-in reasoner wrote ("general", "task:door"); absent otherwise.
  if (!r.code.policy.empty()) j["policy_name"] = r.code.policy;
  j["policy_status"] = toString(r.policy.status);
  json calls = json::array();
  for (const auto& e : r.skillEvents) {
    json c = {{"name", e.call.name}, {"line", e.call.line}, {"result", e.result}, {"note", e.note}, {"ms", e.ms}};
    if (!e.call.part.empty()) c["part"] = e.call.part;
    if (const SkillSpec* spec = findSkill(e.call.name); spec && spec->flagName) c[spec->flagName] = e.call.flag;
    if (e.grasp) c["grasp"] = graspJson(*e.grasp);
    calls.push_back(c);
  }
  j["primitive_calls"] = calls;
  json parts = json::array();
  for (const auto& g : r.partGroundings)
    parts.push_back({{"text", g.text},
                     {"line", g.line},
                     {"boxes", boxesJson(g.boxes)},
                     {"mask_pixels", g.mask.count()},
                     {"part_points", g.cloud.size()},
                     {"artifacts_kept", g.artifactsKept},
                     {"error", g.error.empty() ? json(nullptr) : json(g.error)}});
  j["part_groundings"] = parts;
  json ex = json::array();
  for (const auto& x : r.exchanges) {
    json e = {{"stage", x.stage}, {"backend", x.backend}, {"sent", x.sent}, {"received", x.received}};
    // Only what a backend reported: an offline reasoner has no model, tokens or latency.
    if (!x.model.empty()) e["model"] = x.model;
    if (x.promptTokens >= 0) e["prompt_tokens"] = x.promptTokens;
    if (x.completionTokens >= 0) e["completion_tokens"] = x.completionTokens;
    if (x.latencyMs >= 0) e["latency_ms"] = x.latencyMs;
    ex.push_back(e);
  }
  j["exchanges"] = ex;
  j["policy_log"] = r.policyLog;
  j["error"] = r.error.empty() ? json(nullptr) : json(r.errorStage + ": " + r.error);
  j["error_stage"] = r.errorStage.empty() ? json(nullptr) : json(r.errorStage);
  j["infrastructure_failure"] = r.infrastructureFailure;
  if (!r.safetyEvents.empty()) j["safety_events"] = r.safetyEvents; // only a robot that enforces limits reports any
  return j;
}

// Reading: every field is checked, and an error names the origin and the field.
struct Reader {
  const std::string& origin;

  [[noreturn]] void bad(const std::string& field, const std::string& why) const {
    throw Error("record", origin + ": field '" + field + "' " + why);
  }
  const json& need(const json& j, const char* field) const {
    if (!j.is_object() || !j.contains(field)) bad(field, "is missing");
    return j.at(field);
  }
  std::string str(const json& j, const char* field, bool required = false) const {
    if (!j.contains(field) || j.at(field).is_null()) {
      if (required) bad(field, "is missing");
      return {};
    }
    if (!j.at(field).is_string()) bad(field, "must be a string");
    return j.at(field).get<std::string>();
  }
  double num(const json& j, const char* field, double fallback = 0) const {
    if (!j.contains(field)) return fallback;
    if (!j.at(field).is_number()) bad(field, "must be a number");
    return j.at(field).get<double>();
  }
  std::map<std::string, std::string> strMap(const json& j, const char* field) const {
    std::map<std::string, std::string> m;
    if (!j.contains(field)) return m;
    if (!j.at(field).is_object()) bad(field, "must be an object of strings");
    for (const auto& [k, v] : j.at(field).items()) {
      if (!v.is_string()) bad(std::string(field) + "." + k, "must be a string");
      m[k] = v.get<std::string>();
    }
    return m;
  }
  std::vector<Box> boxes(const json& j, const char* field) const {
    std::vector<Box> out;
    if (!j.contains(field)) return out;
    if (!j.at(field).is_array()) bad(field, "must be an array");
    for (const auto& b : j.at(field)) {
      const json& xy = need(b, "xyxy");
      if (!xy.is_array() || xy.size() != 4 ||
          !std::all_of(xy.begin(), xy.end(), [](const json& v) { return v.is_number(); }))
        bad(std::string(field) + ".xyxy", "must be four numbers");
      Box box;
      box.x0 = xy[0];
      box.y0 = xy[1];
      box.x1 = xy[2];
      box.y1 = xy[3];
      box.score = num(b, "score");
      box.phrase = str(b, "phrase");
      out.push_back(box);
    }
    return out;
  }
  Eigen::Vector3d vec3(const json& j, const char* field) const {
    const json& a = need(j, field);
    if (!a.is_array() || a.size() != 3) bad(field, "must be three numbers");
    return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
  }
  GraspChoice grasp(const json& j) const {
    GraspChoice g;
    g.pose.position = vec3(j, "position");
    g.normal = vec3(j, "normal");
    g.point = j.contains("point") ? vec3(j, "point") : g.pose.position;
    g.selected = std::size_t(num(j, "selected_points"));
    if (j.contains("orientation_wxyz")) {
      const json& q = j.at("orientation_wxyz");
      if (!q.is_array() || q.size() != 4) bad("orientation_wxyz", "must be four numbers");
      g.pose.orientation = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                              q[3].get<double>());
    }
    return g;
  }
};

} // namespace

// Text in a record may come from anywhere (a backend's error, a server's reply, a file name);
// an ill-formed UTF-8 sequence is written as U+FFFD, so a record is always valid JSON.
std::string episodeJson(const EpisodeRecord& rec, int indent) {
  return toJson(rec).dump(indent, ' ', false, json::error_handler_t::replace);
}

EpisodeRecord episodeFromJson(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = parseJson(text);
  } catch (const json::parse_error& e) {
    throw Error("record", origin + " is not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw Error("record", origin + " must hold one JSON object");
  const Reader rd{origin};
  EpisodeRecord r;
  try {
    r.task = rd.str(j, "task", true);
    if (!rd.need(j, "seed").is_number_unsigned()) rd.bad("seed", "must be a non-negative integer");
    r.seed = j.at("seed").get<std::uint64_t>();
    r.instruction = rd.str(j, "instruction");
    try {
      r.variant = parseVariant(rd.str(j, "variant", true));
    } catch (const Error& e) {
      rd.bad("variant", e.what());
    }
    r.backends = rd.strMap(j, "backends");
    r.configuration = rd.strMap(j, "configuration");
    r.inputs = rd.strMap(j, "inputs");
    if (j.contains("verdict")) {
      const json& v = j.at("verdict");
      Verdict vd;
      vd.quantity = rd.str(v, "quantity");
      vd.progress = rd.num(v, "value");
      vd.threshold = rd.num(v, "threshold");
      if (!rd.need(v, "success").is_boolean()) rd.bad("verdict.success", "must be true or false");
      vd.success = v.at("success").get<bool>();
      vd.mechanism = rd.str(v, "hidden_mechanism");
      r.verdict = vd;
    }
    if (j.contains("stages") && j.at("stages").is_array())
      for (const auto& s : j.at("stages")) {
        const std::string name = rd.str(s, "name", true);
        for (Stage st : allStages())
          if (name == toString(st)) r.timings.push_back({st, rd.num(s, "ms")});
      }
    if (j.contains("camera")) {
      const json& c = j.at("camera");
      r.frame.width = r.frame.K.width = int(rd.num(c, "width"));
      r.frame.height = r.frame.K.height = int(rd.num(c, "height"));
      r.frame.K.fx = rd.num(c, "fx");
      r.frame.K.fy = rd.num(c, "fy");
      r.frame.K.cx = rd.num(c, "cx");
      r.frame.K.cy = rd.num(c, "cy");
      const json& T = rd.need(c, "T_world_cam");
      if (!T.is_array() || T.size() != 16) rd.bad("camera.T_world_cam", "must be 16 numbers (row-major 4x4)");
      for (int k = 0; k < 16; ++k) r.frame.T_world_cam.matrix()(k / 4, k % 4) = T[k].get<double>();
    }
    r.description.text = rd.str(j, "description");
    r.description.partName = rd.str(j, "part_name");
    r.groundingPrompt = rd.str(j, "grounding_prompt");
    r.boxes = rd.boxes(j, "boxes");
    if (j.contains("grasp")) r.grasp = rd.grasp(j.at("grasp"));
    r.codeSource = rd.str(j, "policy_source");
    r.code.code = rd.str(j, "policy_code");
    if (j.contains("policy_name")) r.code.policy = rd.str(j, "policy_name");
    if (j.contains("primitive_calls")) {
      if (!j.at("primitive_calls").is_array()) rd.bad("primitive_calls", "must be an array");
      for (const auto& c : j.at("primitive_calls")) {
        SkillEvent e;
        e.call.name = rd.str(c, "name", true);
        e.call.line = int(rd.num(c, "line"));
        e.call.part = rd.str(c, "part");
        for (const SkillSpec& spec : skillSpecs())
          if (spec.flagName && c.contains(spec.flagName)) e.call.flag = c.at(spec.flagName).get<bool>();
        e.result = c.value("result", false);
        e.note = rd.str(c, "note");
        e.ms = rd.num(c, "ms");
        if (c.contains("grasp")) e.grasp = rd.grasp(c.at("grasp"));
        r.skillEvents.push_back(e);
      }
    }
    if (j.contains("part_groundings") && j.at("part_groundings").is_array())
      for (const auto& g : j.at("part_groundings")) {
        PartGrounding pg;
        pg.text = rd.str(g, "text", true);
        pg.line = int(rd.num(g, "line"));
        pg.boxes = rd.boxes(g, "boxes");
        pg.error = rd.str(g, "error");
        if (g.contains("artifacts_kept") && g.at("artifacts_kept").is_boolean())
          pg.artifactsKept = g.at("artifacts_kept").get<bool>();
        r.partGroundings.push_back(pg);
      }
    if (j.contains("exchanges") && j.at("exchanges").is_array())
      for (const auto& x : j.at("exchanges")) {
        TextExchange e;
        e.stage = rd.str(x, "stage");
        e.backend = rd.str(x, "backend");
        e.sent = rd.str(x, "sent");
        e.received = rd.str(x, "received");
        e.model = rd.str(x, "model");
        e.promptTokens = int(rd.num(x, "prompt_tokens", -1));
        e.completionTokens = int(rd.num(x, "completion_tokens", -1));
        e.latencyMs = rd.num(x, "latency_ms", -1);
        r.exchanges.push_back(e);
      }
    if (j.contains("policy_log") && j.at("policy_log").is_array())
      for (const auto& l : j.at("policy_log")) r.policyLog.push_back(l.is_string() ? l.get<std::string>() : l.dump());
    const std::string error = rd.str(j, "error");
    r.errorStage = rd.str(j, "error_stage");
    if (!error.empty()) {
      const std::string prefix = r.errorStage + ": ";
      if (r.errorStage.empty()) { // older records: "stage: message"
        const auto colon = error.find(": ");
        r.errorStage = colon == std::string::npos ? "unknown" : error.substr(0, colon);
        r.error = colon == std::string::npos ? error : error.substr(colon + 2);
      } else {
        r.error = error.rfind(prefix, 0) == 0 ? error.substr(prefix.size()) : error;
      }
    }
    r.infrastructureFailure = j.value("infrastructure_failure", false);
    if (j.contains("safety_events") && j.at("safety_events").is_array())
      for (const auto& e : j.at("safety_events"))
        r.safetyEvents.push_back(e.is_string() ? e.get<std::string>() : e.dump());
  } catch (const json::exception& e) { // a field of the wrong type deep inside
    throw Error("record", origin + ": " + e.what());
  }
  return r;
}

} // namespace adarpg
