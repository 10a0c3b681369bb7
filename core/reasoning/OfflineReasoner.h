#pragma once
/// The embedded offline reasoner: deterministic part descriptions and adaptive policy code,
/// with no network and no model. It stands in for the language model and is reported as
/// "offline" wherever its output appears. For the nine tasks it answers with that task's
/// description and policy ("task:<name>"); for any other object it describes a part the scene
/// declares and writes the general adaptive policy ("general"), which explores the mechanism
/// from the skills' feedback.
#include "core/reasoning/Reasoner.h"

#include <string>
#include <vector>

namespace adarpg {

class OfflineReasoner : public Reasoner {
public:
  std::string name() const override { return "offline"; }
  /// Throws adarpg::Error("describe", ...) for an instruction it has no answer for.
  PartDescription describePart(const Frame& frame, const std::string& instruction) override;
  /// Throws adarpg::Error("plan", ...) for an instruction it has no answer for.
  PolicyCode writePolicy(const std::string& instruction, const PartDescription& part) override;
  /// The scene's task picks the task policy when it is one of the nine; otherwise the declared
  /// parts are described and the general policy is written for them.
  void setScene(const std::string& task, const std::vector<DeclaredPart>& parts) override;

  /// The declared part an instruction names: the one with the longest name, alias or kind
  /// found in it as whole words (its earliest declared on a tie), else the first; -1 for none.
  static int namedPart(const std::string& instruction, const std::vector<DeclaredPart>& parts);
  /// The words the instruction names the part by: that longest name, alias or kind as it is
  /// declared; empty when the instruction holds none of them.
  static std::string namingPhrase(const std::string& instruction, const DeclaredPart& part);
  /// What the policy and the description call a part: its name, else its kind.
  static std::string partLabel(const DeclaredPart& part);
  /// What the instruction asks of the part, for the general policy: "turn" when its verb is a
  /// turn and no other motion ("turn the faucet lever to one side", "rotate the dial"), the
  /// turn being the goal; "open" otherwise ("open the lid", "turn the handle and pull").
  static std::string goalOf(const std::string& instruction);

  /// The task an instruction is about, found by its noun as a whole word ("open the pen",
  /// "open the pressure cooker" or "pressure_cooker"); empty when none matches.
  static std::string taskOf(const std::string& instruction);
  /// The tasks it answers for, in the order of the task list (docs/cli.md).
  static std::vector<std::string> tasks();

private:
  /// The task whose embedded answer applies: the scene's when it is one of the nine, the
  /// instruction's noun when no scene was given; empty means the general answer.
  std::string answerTask(const std::string& instruction) const;

  bool sceneSet_ = false;
  std::string sceneTask_;
  std::vector<DeclaredPart> parts_;
};

} // namespace adarpg
