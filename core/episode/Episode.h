#pragma once
/// One episode of the method as an explicit stage machine over the core interfaces:
/// capture, describe, ground, segment, lift, afford, plan, execute, judge. Each stage keeps
/// its artifact in the EpisodeRecord; the operator may edit the description, the box, the mask
/// or the code and re-run from there (EpisodeRerun.h re-runs a finished episode in a fresh scene).
#include "core/affordance/AffordanceModel.h"
#include "core/perception/Grounding.h"
#include "core/policy/PolicyRunner.h"
#include "core/reasoning/Reasoner.h"
#include "core/robot/Environment.h"
#include "core/skills/PrimitiveSkills.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace adarpg {

enum class Stage { Capture, Describe, Ground, Segment, Lift, Afford, Plan, Execute, Judge, Done };
const char* toString(Stage s);
/// All stages in order (Done excluded).
const std::vector<Stage>& allStages();

/// The paper's ablations: full method, no part description prompt, no affordance model.
enum class Variant { Full, NoPrompt, NoAffordance };
const char* toString(Variant v);
/// Throws adarpg::Error("config", ...) for an unknown name.
Variant parseVariant(const std::string& name);
/// What the "w/o prompt" ablation grounds instead of the model's part description.
inline constexpr const char kGenericPrompt[] = "object part";

/// The interchangeable implementations of the stages.
struct Backends {
  std::shared_ptr<Reasoner> reasoner;
  std::shared_ptr<Grounder> grounder;
  std::shared_ptr<Segmenter> segmenter;
  std::shared_ptr<AffordanceModel> affordance;
  std::shared_ptr<PolicyRunner> policy;
};

struct EpisodeConfig {
  std::uint64_t seed = 0;
  Variant variant = Variant::Full;
  std::optional<std::string> policyCode; ///< given code replaces the reasoner's (--policy-file)
  std::string policyCodeSource = "file"; ///< how given code is labelled in the record
  /// Artifacts given in place of a stage's output (an operator's edit, or a recorded one when
  /// re-running): the stage then uses them instead of its backend, and says so in `inputs`.
  std::optional<PartDescription> description; ///< replaces the reasoner's description
  std::optional<Box> box;                     ///< replaces the grounder's boxes
  std::optional<Mask> mask;                   ///< replaces the segmenter's mask
  std::map<std::string, std::string> givenBy; ///< stage -> label of its given artifact; absent: "operator"
  SkillParams skills;
  PolicyLimits limits;
};

struct StageTiming {
  Stage stage;
  double ms = 0;
};

/// The texts a stage sent to its backend and received back (prompts and replies).
struct TextExchange {
  std::string stage, backend, sent, received;
  std::string model;     ///< a language model's own name for itself; empty otherwise
  int promptTokens = -1; ///< a language model's token counts; -1 when none were reported
  int completionTokens = -1;
  double latencyMs = -1; ///< request to reply; -1 when the backend did not measure it
};

/// A part named by the policy mid-episode (grasp_part("the door handle")): grounded afresh
/// through the grounder, segmenter and affordance model on a new capture.
/// What one episode grounds for the parts its policy names, bounded: a policy within its call
/// limit could otherwise name 400 parts and make the host perceive and keep 400 captures.
/// At most this many distinct part texts are grounded; a call naming another answers False.
constexpr std::size_t kMaxPartTexts = 8;
/// The first this many groundings keep their frame, mask, cloud and scores in the record; later
/// ones keep their text, line, boxes and error (artifactsKept false).
constexpr std::size_t kMaxKeptGroundings = 16;

struct PartGrounding {
  std::string text;
  int line = 0;              ///< policy line of the skill call that named it
  bool artifactsKept = true; ///< false past kMaxKeptGroundings: frame, mask, cloud, scores dropped
  Frame frame;
  std::vector<Box> boxes;
  Mask mask;
  PartCloud cloud;
  std::vector<float> scores;
  std::string error; ///< why grounding failed; empty when it succeeded
};

struct EpisodeRecord {
  std::string task, instruction;
  std::uint64_t seed = 0;
  Variant variant = Variant::NoAffordance;
  std::map<std::string, std::string> backends; ///< stage -> implementation name

  Frame frame;
  PartDescription description;
  std::string groundingPrompt; ///< text sent to the grounder (the description, or generic)
  std::vector<Box> boxes;
  Mask mask;
  PartCloud cloud;
  std::vector<float> scores;
  std::optional<GraspChoice> grasp;
  PolicyCode code;
  std::string codeSource; ///< who wrote the code: the reasoner's name, "file" or "operator"
  PolicyResult policy;
  std::vector<SkillEvent> skillEvents;
  std::vector<std::string> policyLog;
  std::optional<Verdict> verdict;
  std::vector<TextExchange> exchanges;              ///< describe, ground, plan (and mid-policy grounds)
  std::vector<PartGrounding> partGroundings;        ///< parts named by the policy, in call order
  std::map<std::string, std::string> inputs;        ///< stage -> "operator"/"recorded" where given, not computed
  std::map<std::string, std::string> configuration; ///< how it was asked for (reasoner, grounder...), for replay
  std::vector<std::string> safetyEvents;            ///< limit hits, refusals and stops the robot reported, with reasons

  std::vector<StageTiming> timings;
  std::string error; ///< first failure, empty when none
  std::string errorStage;
  bool infrastructureFailure = false; ///< the episode could not run (camera, interpreter)
  bool success() const { return verdict && verdict->success; }
};

class Episode {
public:
  /// Throws adarpg::Error("config", ...) when a backend is missing.
  Episode(Environment& env, Backends backends, EpisodeConfig config);

  Stage next() const { return next_; }
  bool finished() const { return next_ == Stage::Done; }
  /// Runs the next stage. A stage that fails records the error and the episode goes straight
  /// to judging, so the simulator still gives its verdict. Returns false once finished.
  bool step();
  void runToEnd();

  /// Operator edits: replace the description (re-ground from it), the chosen box (re-segment),
  /// the mask (re-lift and re-score) or the code (re-execute). Later stages are re-run from
  /// there by stepping again. Each throws adarpg::Error("edit", ...) once the arm has acted
  /// (use rerunConfig() and a fresh scene then) or before the edited stage has produced anything.
  void setDescription(const std::string& text);
  void setBox(const Box& box);
  /// The mask must have the frame's size.
  void setMask(const Mask& mask);
  void setPolicyCode(const std::string& code);

  /// Observer of every skill call while executing (called on the executing thread).
  void setSkillObserver(std::function<void(const SkillEvent&)> o) { skillObserver_ = std::move(o); }
  void setCancel(std::function<bool()> c) { cancel_ = std::move(c); }
  /// Records a stop or limit the robot did not report itself (an operator's emergency stop
  /// reaching an arm in process) in `safetyEvents`, after the robot's own. Call on the thread
  /// that steps the episode.
  void addSafetyEvent(const std::string& event);

  const EpisodeRecord& record() const { return rec_; }

private:
  void runStage(Stage s);
  /// The perception chain, one link each, with its checks (each throws adarpg::Error naming
  /// its stage); the episode's own stages and the parts the policy names (locate) both go
  /// through these.
  void capture(Frame& out);
  void ground(const Frame& frame, const std::string& text, std::vector<Box>& out);
  void segment(const Frame& frame, const Box& box, const std::string& text, Mask& out);
  void lift(const Frame& frame, const Mask& mask, PartCloud& out);
  void afford(const PartCloud& cloud, std::vector<float>& out);
  LocatedPart locate(const std::string& text);
  /// Past kMaxKeptGroundings, empties the grounding's frame, mask, cloud and scores.
  void dropArtifactsPastBound(PartGrounding& g) const;
  void fail(Stage s, const std::string& message, bool infrastructure = false);
  void clearFailure();
  void beginEdit(Stage edited, const char* what);
  std::string givenBy(Stage s) const;
  void exchange(Stage s, const std::string& backend, std::string sent, std::string received);
  /// The reasoner's model, token counts and latency, on the exchange just recorded.
  void addUsage(const ReasonerExchange& x);

  Environment& env_;
  Backends be_;
  EpisodeConfig cfg_;
  EpisodeRecord rec_;
  Stage next_ = Stage::Capture;
  bool executed_ = false; ///< the arm has acted: earlier stages can no longer be re-run
  std::function<void(const SkillEvent&)> skillObserver_;
  std::function<bool()> cancel_;
  std::vector<std::string> ownSafetyEvents_;
};

} // namespace adarpg
