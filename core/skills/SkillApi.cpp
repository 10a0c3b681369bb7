#include "core/skills/SkillApi.h"
#include "core/policy/PolicyRunner.h"

#include <algorithm>

namespace adarpg {

const std::vector<SkillSpec>& skillSpecs() {
  static const std::vector<SkillSpec> table = {
      {Skill::Grasp, "grasp_part", true, nullptr, true, false,
       "find the part, approach it along its surface normal and close the gripper on it"},
      {Skill::Touch, "touch_part", true, nullptr, true, false,
       "the same approach with the gripper closed, to press the part without grasping it"},
      {Skill::Release, "release_part", false, nullptr, true, false, "open the gripper and back off"},
      {Skill::Push, "push_part", false, nullptr, true, false,
       "move the gripper one step forward along its own axis, toward the part"},
      {Skill::Pull, "pull_part", false, nullptr, true, true,
       "move the gripper one step backward along its own axis, away from the object"},
      {Skill::Rotate, "rotate_part", false, "clockwise", true, true,
       "turn the gripper one step about its own axis, clockwise as seen from the hand"},
      {Skill::Move, "move_part", false, "positive", true, true,
       "move the gripper one step sideways along its finger axis"},
  };
  return table;
}

const std::vector<HelperSpec>& helperSpecs() {
  static const std::vector<HelperSpec> table = {
      {"random", "", "a number in [0, 1), seeded with the episode"},
      {"log", "message", "write a line to the episode log"},
  };
  return table;
}

const SkillSpec* findSkill(const std::string& name) {
  const auto& t = skillSpecs();
  const auto it = std::find_if(t.begin(), t.end(), [&](const SkillSpec& s) { return name == s.name; });
  return it == t.end() ? nullptr : &*it;
}

const SkillSpec& skillSpec(Skill id) {
  const auto& t = skillSpecs();
  const auto it = std::find_if(t.begin(), t.end(), [&](const SkillSpec& s) { return s.id == id; });
  return it == t.end() ? t.front() : *it; // the table holds every id; front() only silences the compiler
}

std::vector<std::string> apiNames() {
  std::vector<std::string> names;
  for (const auto& s : skillSpecs()) names.emplace_back(s.name);
  for (const auto& h : helperSpecs()) names.emplace_back(h.name);
  return names;
}

std::string signatureOf(const SkillSpec& skill) {
  std::string params;
  if (skill.takesPart) params = "part=None";
  if (skill.flagName)
    params += std::string(params.empty() ? "" : ", ") + skill.flagName + (skill.flagDefault ? "=True" : "=False");
  return std::string(skill.name) + "(" + params + ")";
}

std::string signatureOf(const HelperSpec& helper) { return std::string(helper.name) + "(" + helper.parameters + ")"; }

std::string argumentsOf(const SkillCall& call) {
  const SkillSpec* spec = findSkill(call.name);
  if (!spec) return {};
  std::string args;
  if (spec->takesPart && !call.part.empty()) args = "part=\"" + call.part + "\"";
  if (spec->flagName) args += std::string(args.empty() ? "" : ", ") + spec->flagName + (call.flag ? "=True" : "=False");
  return args;
}

} // namespace adarpg
