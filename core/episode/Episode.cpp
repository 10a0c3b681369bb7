#include "episode/Episode.h"
#include "common/Error.h"
#include "geometry/PartCloud.h"
#include "reasoning/LlmError.h"

#include <chrono>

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
  static const std::vector<Stage> s = {Stage::Capture, Stage::Describe, Stage::Ground,
                                       Stage::Segment, Stage::Lift,     Stage::Afford,
                                       Stage::Plan,    Stage::Execute,  Stage::Judge};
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
// The "w/o prompt" ablation grounds a generic phrase instead of the model's description.
const char* kGenericPrompt = "object part";
} // namespace

Episode::Episode(Environment& env, Backends backends, EpisodeConfig config)
    : env_(env), be_(std::move(backends)), cfg_(std::move(config)) {
  if (!be_.reasoner || !be_.grounder || !be_.segmenter || !be_.affordance || !be_.policy)
    throw Error("config", "an episode needs a reasoner, grounder, segmenter, affordance model and policy runner");
  cfg_.limits.seed = cfg_.seed; // the policy's random() is part of the seeded episode
  rec_.task = env.task();
  rec_.instruction = env.instruction();
  rec_.seed = cfg_.seed;
  rec_.variant = cfg_.variant;
  rec_.backends = {{"camera", env.camera().name()},
                   {"reasoner", be_.reasoner->name()},
                   {"grounder", be_.grounder->name()},
                   {"segmenter", be_.segmenter->name()},
                   {"affordance", be_.affordance->name()},
                   {"policy", cfg_.policyCode ? std::string("file") : be_.reasoner->name()},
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

bool Episode::step() {
  if (finished()) return false;
  const Stage s = next_;
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  try {
    runStage(s);
  } catch (const LlmError& e) { // no answer at all (key, quota, network) means it could not run
    fail(s, e.what(), !e.modelAnswered());
    ok = false;
  } catch (const Error& e) {
    fail(s, e.what(), s == Stage::Capture);
    ok = false;
  } catch (const std::exception& e) {
    fail(s, std::string("unexpected failure: ") + e.what(), true);
    ok = false;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  rec_.timings.push_back({s, ms});
  if (s == Stage::Judge) next_ = Stage::Done;
  else if (!ok || !rec_.error.empty()) next_ = Stage::Judge; // the simulator still judges
  else next_ = static_cast<Stage>(static_cast<int>(s) + 1);
  return !finished();
}

void Episode::runToEnd() {
  while (step()) {
  }
}

void Episode::clearFailure() {
  rec_.error.clear();
  rec_.errorStage.clear();
  rec_.infrastructureFailure = false;
  rec_.verdict.reset();
}

void Episode::setDescription(const std::string& text) {
  if (executed_)
    throw Error("edit", "the arm has already acted in this episode; start a new one to re-run from the description");
  if (static_cast<int>(next_) <= static_cast<int>(Stage::Describe))
    throw Error("edit", "there is no description to replace yet; step past the describe stage first");
  rec_.description.text = text;
  rec_.boxes.clear();
  rec_.mask = {};
  rec_.cloud = {};
  rec_.scores.clear();
  clearFailure();
  next_ = Stage::Ground;
}

void Episode::setPolicyCode(const std::string& code) {
  if (executed_)
    throw Error("edit", "the arm has already acted in this episode; start a new one to run other code");
  // The operator's code replaces the plan, now and if planning runs again.
  cfg_.policyCode = code;
  cfg_.policyCodeSource = "operator";
  rec_.code.code = code;
  rec_.codeSource = "operator";
  if (next_ == Stage::Judge || next_ == Stage::Done) { // a failure sent it to judging: go back
    clearFailure();
    next_ = rec_.cloud.size() > 0 ? Stage::Execute : Stage::Capture;
  } else if (next_ == Stage::Plan) {
    next_ = Stage::Execute;
  }
}

LocatedPart Episode::locate(const std::string& text) {
  if (text.empty()) {
    if (rec_.cloud.size() == 0) throw Error("afford", "no part cloud has been made in this episode");
    return {rec_.description.text, rec_.cloud, rec_.scores};
  }
  // A named part: perceive it afresh from a new capture.
  Frame f = env_.camera().capture();
  auto boxes = be_.grounder->ground(f, text);
  if (boxes.empty()) throw Error("ground", "nothing in the image matches \"" + text + "\"");
  Mask m = be_.segmenter->segment(f, boxes.front());
  PartCloud c = backProject(f, m);
  return {text, c, be_.affordance->score(c)};
}

void Episode::runStage(Stage s) {
  switch (s) {
  case Stage::Capture:
    rec_.frame = env_.camera().capture();
    if (rec_.frame.width <= 0 || rec_.frame.rgb.empty()) throw Error("capture", "the camera returned an empty frame");
    break;
  case Stage::Describe:
    rec_.description = be_.reasoner->describePart(rec_.frame, rec_.instruction);
    if (rec_.description.text.empty()) throw Error("describe", "the reasoner returned an empty part description");
    break;
  case Stage::Ground:
    rec_.groundingPrompt = cfg_.variant == Variant::NoPrompt ? kGenericPrompt : rec_.description.text;
    rec_.boxes = be_.grounder->ground(rec_.frame, rec_.groundingPrompt);
    if (rec_.boxes.empty())
      throw Error("ground", "the grounder found no box for \"" + rec_.groundingPrompt + "\"");
    break;
  case Stage::Segment:
    rec_.mask = be_.segmenter->segment(rec_.frame, rec_.boxes.front());
    if (rec_.mask.count() == 0) throw Error("segment", "the segmenter returned an empty mask");
    break;
  case Stage::Lift:
    rec_.cloud = backProject(rec_.frame, rec_.mask);
    break;
  case Stage::Afford:
    rec_.scores = be_.affordance->score(rec_.cloud);
    if (rec_.scores.size() != rec_.cloud.size())
      throw Error("afford", "the affordance model returned " + std::to_string(rec_.scores.size()) +
                                " scores for " + std::to_string(rec_.cloud.size()) + " points");
    break;
  case Stage::Plan:
    if (cfg_.policyCode) {
      rec_.code.code = *cfg_.policyCode;
      rec_.codeSource = cfg_.policyCodeSource;
    } else {
      rec_.code = be_.reasoner->writePolicy(rec_.instruction, rec_.description);
      rec_.codeSource = be_.reasoner->name();
    }
    break;
  case Stage::Execute: {
    PrimitiveSkills skills(env_.arm(), [this](const std::string& t) { return locate(t); }, cfg_.skills);
    if (skillObserver_) skills.setObserver(skillObserver_);
    if (cancel_) skills.setCancel(cancel_);
    rec_.policy = be_.policy->run(rec_.code.code, skills, cfg_.limits);
    rec_.skillEvents = skills.events();
    executed_ = executed_ || !rec_.skillEvents.empty(); // rejected code never moved the arm
    rec_.policyLog = skills.logLines();
    rec_.grasp = skills.lastGrasp();
    if (!rec_.policy.ok()) // a runtime that never started means the episode could not run
      fail(Stage::Execute, rec_.policy.summary(),
           rec_.policy.status == PolicyResult::Status::Crashed && rec_.policy.skillCalls == 0);
    break;
  }
  case Stage::Judge:
    rec_.verdict = env_.judge();
    break;
  case Stage::Done:
    break;
  }
}

} // namespace adarpg
