#include "core/episode/Episode.h"
#include "core/common/Error.h"
#include "core/geometry/MountSurface.h"
#include "core/geometry/PartCloud.h"
#include "core/reasoning/LlmError.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <sstream>

namespace adarpg {

const char* toString(Stage s) {
  switch (s) {
  case Stage::Capture: return "capture";
  case Stage::Describe: return "describe";
  case Stage::Ground: return "ground";
  case Stage::Segment: return "segment";
  case Stage::Lift: return "lift";
  case Stage::Afford: return "afford";
  case Stage::Plan: return "plan";
  case Stage::Execute: return "execute";
  case Stage::Judge: return "judge";
  case Stage::Done: return "done";
  }
  return "?";
}

const std::vector<Stage>& allStages() {
  static const std::vector<Stage> s = {Stage::Capture, Stage::Describe, Stage::Ground,  Stage::Segment, Stage::Lift,
                                       Stage::Afford,  Stage::Plan,     Stage::Execute, Stage::Judge};
  return s;
}

const char* toString(Variant v) {
  switch (v) {
  case Variant::Full: return "full";
  case Variant::NoPrompt: return "no-prompt";
  case Variant::NoAffordance: return "no-affordance";
  }
  return "?";
}

Variant parseVariant(const std::string& name) {
  if (name == "full") return Variant::Full;
  if (name == "no-prompt") return Variant::NoPrompt;
  if (name == "no-affordance") return Variant::NoAffordance;
  throw Error("config", "unknown variant '" + name + "' (full, no-prompt, no-affordance)");
}

namespace {

/// What a grounder answered, as text for the record's exchanges.
std::string describeBoxes(const std::vector<Box>& boxes) {
  std::ostringstream o;
  for (const auto& b : boxes)
    o << "[" << b.x0 << ", " << b.y0 << ", " << b.x1 << ", " << b.y1 << "] " << b.score << " \"" << b.phrase << "\"\n";
  return boxes.empty() ? std::string("no box") : o.str();
}
} // namespace

void Episode::exchange(Stage s, const std::string& backend, std::string sent, std::string received) {
  TextExchange& e = rec_.exchanges.emplace_back();
  e.stage = toString(s);
  e.backend = backend;
  e.sent = std::move(sent);
  e.received = std::move(received);
}

void Episode::addUsage(const ReasonerExchange& x) {
  TextExchange& e = rec_.exchanges.back();
  e.model = x.model;
  e.promptTokens = x.promptTokens;
  e.completionTokens = x.completionTokens;
  e.latencyMs = x.latencyMs;
}

Episode::Episode(Environment& env, Backends backends, EpisodeConfig config)
    : env_(env), be_(std::move(backends)), cfg_(std::move(config)) {
  if (!be_.reasoner || !be_.grounder || !be_.segmenter || !be_.affordance || !be_.policy)
    throw Error("config", "an episode needs a reasoner, grounder, segmenter, affordance model and policy runner");
  cfg_.limits.seed = cfg_.seed; // the policy's random() is part of the seeded episode
  rec_.task = env.task();
  rec_.instruction = env.instruction();
  rec_.seed = cfg_.seed;
  rec_.variant = cfg_.variant;
  // What a model would see in the image, for the reasoners and grounders that read it.
  const std::vector<DeclaredPart> parts = env.declaredParts();
  be_.reasoner->setScene(rec_.task, parts);
  be_.grounder->setDeclaredParts(parts);
  rec_.backends = {{"camera", env.camera().name()},
                   {"reasoner", be_.reasoner->name()},
                   {"grounder", be_.grounder->name()},
                   {"segmenter", be_.segmenter->name()},
                   {"affordance", be_.affordance->name()},
                   {"policy", cfg_.policyCode ? cfg_.policyCodeSource : be_.reasoner->name()},
                   {"runtime", "python-sandbox " + be_.policy->interpreter()},
                   {"arm", env.arm().name()}};
}

void Episode::fail(Stage s, const std::string& message, bool infrastructure) {
  if (rec_.error.empty()) {
    rec_.error = message;
    rec_.errorStage = toString(s);
    rec_.infrastructureFailure = infrastructure;
  }
}

namespace {

/// The episode's cancel, given to the backends that wait on a server (the language model, a
/// remote grounder) for one stage, and taken back after it: the backends outlive the episode.
class BackendCancelScope {
public:
  BackendCancelScope(const Backends& b, const std::function<bool()>& cancel) : b_(b), set_(bool(cancel)) {
    if (!set_) return;
    if (b_.reasoner) b_.reasoner->setCancel(cancel);
    if (b_.grounder) b_.grounder->setCancel(cancel);
  }
  ~BackendCancelScope() {
    if (!set_) return;
    if (b_.reasoner) b_.reasoner->setCancel({});
    if (b_.grounder) b_.grounder->setCancel({});
  }
  BackendCancelScope(const BackendCancelScope&) = delete;
  BackendCancelScope& operator=(const BackendCancelScope&) = delete;

private:
  const Backends& b_;
  bool set_;
};

} // namespace

bool Episode::step() {
  if (finished()) return false;
  const Stage s = next_;
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  try {
    const BackendCancelScope cancellable(be_, cancel_);
    runStage(s);
  } catch (const LlmError& e) { // no answer at all (key, quota, network) means it could not run
    fail(s, e.what(), !e.modelAnswered());
    ok = false;
  } catch (const Error& e) { // cut short by a cancel (a server request) or a lost robot, it could not run either
    fail(s, e.what(), s == Stage::Capture || e.stage() == "robot" || (cancel_ && cancel_()));
    ok = false;
  } catch (const std::exception& e) {
    fail(s, std::string("unexpected failure: ") + e.what(), true);
    ok = false;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  rec_.timings.push_back({s, ms});
  rec_.safetyEvents = env_.safetyEvents();
  rec_.safetyEvents.insert(rec_.safetyEvents.end(), ownSafetyEvents_.begin(), ownSafetyEvents_.end());
  if (s == Stage::Judge)
    next_ = Stage::Done;
  else if (!ok || !rec_.error.empty())
    next_ = Stage::Judge; // the simulator still judges
  else
    next_ = static_cast<Stage>(static_cast<int>(s) + 1);
  return !finished();
}

void Episode::runToEnd() {
  while (step()) {}
}

void Episode::clearFailure() {
  rec_.error.clear();
  rec_.errorStage.clear();
  rec_.infrastructureFailure = false;
  rec_.verdict.reset();
}

void Episode::beginEdit(Stage edited, const char* what) {
  if (executed_)
    throw Error("edit", std::string("the arm has already acted in this episode; re-run it in a fresh scene "
                                    "(rerunConfig) to change the ") +
                            what);
  const bool ran = std::any_of(rec_.timings.begin(), rec_.timings.end(),
                               [&](const StageTiming& t) { return t.stage == edited; });
  if (!ran)
    throw Error("edit", std::string("there is no ") + what + " to replace yet; step past the " + toString(edited) +
                            " stage first");
  clearFailure();
}

std::string Episode::givenBy(Stage s) const {
  const auto it = cfg_.givenBy.find(toString(s));
  return it == cfg_.givenBy.end() ? "operator" : it->second;
}

void Episode::setDescription(const std::string& text) {
  beginEdit(Stage::Describe, "description");
  rec_.description.text = text;
  cfg_.description = rec_.description; // planning again uses it too
  rec_.inputs["describe"] = cfg_.givenBy["describe"] = "operator";
  rec_.boxes.clear();
  rec_.mask = {};
  rec_.cloud = {};
  rec_.scores.clear();
  next_ = Stage::Ground;
}

void Episode::setBox(const Box& box) {
  beginEdit(Stage::Ground, "box");
  if (!(box.area() > 0)) throw Error("edit", "the box is empty (x1 must exceed x0 and y1 exceed y0)");
  cfg_.box = box;
  rec_.inputs["ground"] = cfg_.givenBy["ground"] = "operator";
  rec_.boxes = {box};
  rec_.mask = {};
  rec_.cloud = {};
  rec_.scores.clear();
  next_ = Stage::Segment;
}

void Episode::setMask(const Mask& mask) {
  beginEdit(Stage::Segment, "mask");
  if (mask.width != rec_.frame.width || mask.height != rec_.frame.height ||
      mask.data.size() != std::size_t(mask.width) * mask.height)
    throw Error("edit", "the mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                            ", the camera frame " + std::to_string(rec_.frame.width) + "x" +
                            std::to_string(rec_.frame.height));
  if (mask.count() == 0) throw Error("edit", "the mask selects no pixel");
  cfg_.mask = mask;
  rec_.inputs["segment"] = cfg_.givenBy["segment"] = "operator";
  rec_.mask = mask;
  rec_.cloud = {};
  rec_.scores.clear();
  next_ = Stage::Lift;
}

void Episode::setPolicyCode(const std::string& code) {
  if (executed_) throw Error("edit", "the arm has already acted in this episode; start a new one to run other code");
  // The operator's code replaces the plan, now and if planning runs again.
  cfg_.policyCode = code;
  cfg_.policyCodeSource = "operator";
  rec_.code = {code, {}};
  rec_.codeSource = "operator";
  if (next_ == Stage::Judge || next_ == Stage::Done) { // a failure sent it to judging: go back
    clearFailure();
    next_ = rec_.cloud.size() > 0 ? Stage::Execute : Stage::Capture;
  } else if (next_ == Stage::Plan) {
    next_ = Stage::Execute;
  }
}

void Episode::addSafetyEvent(const std::string& event) {
  ownSafetyEvents_.push_back(event);
  rec_.safetyEvents = env_.safetyEvents();
  rec_.safetyEvents.insert(rec_.safetyEvents.end(), ownSafetyEvents_.begin(), ownSafetyEvents_.end());
}

LocatedPart Episode::locate(const std::string& text) {
  if (text.empty()) {
    if (rec_.cloud.size() == 0) throw Error("afford", "no part cloud has been made in this episode");
    return {rec_.description.text, rec_.cloud, rec_.scores, mountNormal(rec_.frame, rec_.mask, rec_.cloud)};
  }
  // A named part: perceive it afresh from a new capture, through the same backends as the
  // episode's own part, and keep its artifacts, within the episode's bounds.
  std::set<std::string> texts;
  for (const PartGrounding& g : rec_.partGroundings) texts.insert(g.text);
  if (!texts.count(text) && texts.size() >= kMaxPartTexts)
    throw PartRefused("ground", "not grounded: at most " + std::to_string(kMaxPartTexts) +
                                    " distinct part texts are grounded per episode, and \"" + text.substr(0, 200) +
                                    "\" would be one more");
  PartGrounding& g = rec_.partGroundings.emplace_back();
  g.text = text;
  LocatedPart found;
  try {
    capture(g.frame);
    ground(g.frame, text, g.boxes);
    segment(g.frame, g.boxes.front(), text, g.mask);
    lift(g.frame, g.mask, g.cloud);
    afford(g.cloud, g.scores);
    found = {text, g.cloud, g.scores, mountNormal(g.frame, g.mask, g.cloud)};
  } catch (const Error& e) {
    g.error = e.stage() + ": " + e.what();
    dropArtifactsPastBound(g);
    throw;
  }
  dropArtifactsPastBound(g);
  return found;
}

void Episode::dropArtifactsPastBound(PartGrounding& g) const {
  if (rec_.partGroundings.size() <= kMaxKeptGroundings) return;
  g.artifactsKept = false;
  g.frame = Frame();
  g.mask = Mask();
  g.cloud = PartCloud();
  g.scores.clear();
  g.scores.shrink_to_fit();
}

// Each link keeps what its backend answered in `out` before checking it, so the record
// shows what a failed link got.
void Episode::capture(Frame& out) {
  out = env_.camera().capture();
  if (out.width <= 0 || out.rgb.empty()) throw Error("capture", "the camera returned an empty frame");
}

void Episode::ground(const Frame& frame, const std::string& text, std::vector<Box>& out) {
  out = be_.grounder->ground(frame, text);
  exchange(Stage::Ground, be_.grounder->name(), text, describeBoxes(out));
  if (out.empty()) throw Error("ground", "the grounder found no box for \"" + text + "\"");
}

void Episode::segment(const Frame& frame, const Box& box, const std::string& text, Mask& out) {
  out = be_.segmenter->segment(frame, box);
  if (out.count() == 0) throw Error("segment", "the segmenter returned an empty mask for \"" + text + "\"");
  // The robot's own pixels are never the part, whatever the segmenter took in.
  if (frame.selfMask.size() == out.data.size()) {
    for (std::size_t i = 0; i < out.data.size(); ++i)
      if (frame.selfMask[i]) out.data[i] = 0;
    if (out.count() == 0)
      throw Error("segment", "the mask for \"" + text + "\" lies on the robot's own body (its self-mask)");
  }
}

void Episode::lift(const Frame& frame, const Mask& mask, PartCloud& out) {
  out = backProject(frame, mask); // throws for an empty mask or one without depth under it
}

void Episode::afford(const PartCloud& cloud, std::vector<float>& out) {
  out = be_.affordance->score(cloud);
  if (out.size() != cloud.size())
    throw Error("afford", "the affordance model returned " + std::to_string(out.size()) + " scores for " +
                              std::to_string(cloud.size()) + " points");
}

void Episode::runStage(Stage s) {
  switch (s) {
  case Stage::Capture: capture(rec_.frame); break;
  case Stage::Describe:
    if (cfg_.description) {
      rec_.description = *cfg_.description;
      rec_.inputs["describe"] = givenBy(s);
    } else {
      rec_.description = be_.reasoner->describePart(rec_.frame, rec_.instruction);
      const ReasonerExchange x = be_.reasoner->lastExchange();
      // A backend that sends no text (offline) is given the instruction and answers the description.
      exchange(s, be_.reasoner->name(), x.sent.empty() ? rec_.instruction : x.sent,
               x.received.empty() ? rec_.description.text : x.received);
      addUsage(x);
    }
    if (rec_.description.text.empty()) throw Error("describe", "the reasoner returned an empty part description");
    break;
  case Stage::Ground:
    rec_.groundingPrompt = cfg_.variant == Variant::NoPrompt ? kGenericPrompt : rec_.description.text;
    if (cfg_.box) {
      rec_.boxes = {*cfg_.box};
      rec_.inputs["ground"] = givenBy(s);
    } else {
      ground(rec_.frame, rec_.groundingPrompt, rec_.boxes);
    }
    break;
  case Stage::Segment:
    if (cfg_.mask) {
      rec_.mask = *cfg_.mask;
      rec_.inputs["segment"] = givenBy(s);
      if (rec_.mask.count() == 0) throw Error("segment", "the segmenter returned an empty mask");
    } else {
      segment(rec_.frame, rec_.boxes.front(), rec_.groundingPrompt, rec_.mask);
    }
    break;
  case Stage::Lift: lift(rec_.frame, rec_.mask, rec_.cloud); break;
  case Stage::Afford: afford(rec_.cloud, rec_.scores); break;
  case Stage::Plan:
    if (cfg_.policyCode) {
      rec_.code = {*cfg_.policyCode, {}};
      rec_.codeSource = cfg_.policyCodeSource;
    } else {
      rec_.code = be_.reasoner->writePolicy(rec_.instruction, rec_.description);
      rec_.codeSource = be_.reasoner->name();
      const ReasonerExchange x = be_.reasoner->lastExchange();
      exchange(s, be_.reasoner->name(), x.sent.empty() ? rec_.instruction + "\n" + rec_.description.text : x.sent,
               x.received.empty() ? rec_.code.code : x.received);
      addUsage(x);
    }
    break;
  case Stage::Execute: {
    PrimitiveSkills skills(
        env_.arm(), [this](const std::string& t) { return locate(t); }, cfg_.skills);
    if (skillObserver_) skills.setObserver(skillObserver_);
    const std::size_t groundedBefore = rec_.partGroundings.size();
    if (cancel_) skills.setCancel(cancel_);
    rec_.policy = be_.policy->run(rec_.code.code, skills, cfg_.limits);
    rec_.skillEvents = skills.events();
    // Each named grasp/touch grounded its part once, in call order: give each grounding its line.
    for (std::size_t i = groundedBefore, k = 0; i < rec_.partGroundings.size(); ++i) {
      while (k < rec_.skillEvents.size() && rec_.skillEvents[k].call.part != rec_.partGroundings[i].text) ++k;
      if (k < rec_.skillEvents.size()) rec_.partGroundings[i].line = rec_.skillEvents[k++].call.line;
    }
    executed_ = executed_ || !rec_.skillEvents.empty(); // rejected code never moved the arm
    rec_.policyLog = skills.logLines();
    rec_.grasp = skills.lastGrasp();
    if (!rec_.policy.ok()) // a runtime that never started means the episode could not run
      fail(Stage::Execute, rec_.policy.summary(),
           rec_.policy.status == PolicyResult::Status::Crashed && rec_.policy.skillCalls == 0);
    break;
  }
  case Stage::Judge: rec_.verdict = env_.judge(); break;
  case Stage::Done: break;
  }
}

} // namespace adarpg
