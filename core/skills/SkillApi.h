#pragma once
/// The skill API a policy calls, as one table: the primitive skills with their argument
/// (a `part` text or a boolean flag), whether they need a held part, and the helpers the
/// sandbox offers beside them. The policy runner, the sandbox (which is handed the table),
/// the primitive skills, the episode record and the code editor all read it from here.
#include <string>
#include <vector>

namespace adarpg {

struct SkillCall;

/// The primitive skills, for dispatch on the host side.
enum class Skill { Grasp, Touch, Release, Push, Pull, Rotate, Move };

/// One primitive skill of the policy API.
struct SkillSpec {
  Skill id;
  const char* name;     ///< the Python function's name, e.g. "rotate_part"
  bool takesPart;       ///< takes `part=None`: text naming the part, None for the described one
  const char* flagName; ///< the boolean parameter (`clockwise`, `positive`); nullptr: none
  bool flagDefault;     ///< the flag's value when the policy leaves it out
  bool needsHeldPart;   ///< fails without moving when nothing is in the gripper
  const char* summary;  ///< one line on what the skill does
};

/// A function the policy may call besides the skills; the sandbox implements these itself.
struct HelperSpec {
  const char* name;       ///< e.g. "log"
  const char* parameters; ///< as Python writes them, e.g. "message"
  const char* summary;
};

/// The primitive skills, in the order the prompt and the documentation list them.
const std::vector<SkillSpec>& skillSpecs();
/// The helpers of the API (random, log), in the same sense.
const std::vector<HelperSpec>& helperSpecs();
/// The skill called `name`; nullptr when there is none.
const SkillSpec* findSkill(const std::string& name);
/// The skill with the given id (every id has one).
const SkillSpec& skillSpec(Skill id);
/// Every name of the API, skills first, then helpers.
std::vector<std::string> apiNames();

/// The Python signature, e.g. "grasp_part(part=None)", "rotate_part(clockwise=True)".
std::string signatureOf(const SkillSpec& skill);
/// The Python signature of a helper, e.g. "log(message)".
std::string signatureOf(const HelperSpec& helper);
/// The arguments of a call as Python would write them, e.g. `clockwise=False` or
/// `part="the door handle"`; empty when the call gave none worth showing.
std::string argumentsOf(const SkillCall& call);

} // namespace adarpg
