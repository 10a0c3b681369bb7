#include "reasoning/OfflineReasoner.h"
#include "common/Error.h"

#include <QFile>

namespace adarpg {
namespace {

struct Answer {
  const char* keyword;     // found in the instruction
  const char* description; // what a model would say about the functional part
  const char* partName;
  const char* policy;      // resource holding the adaptive policy
};

const Answer kAnswers[] = {
    {"bottle",
     "A bottle stands upright on a table, with a robot arm beside it. The functional part is "
     "the screw cap on top of the bottle: it has to be turned until it comes loose and then "
     "lifted off. Ignore the robot arm and the bottle's body.",
     "cap", ":/policies/bottle.py"},
};

const Answer& answerFor(const std::string& instruction, const char* stage) {
  for (const auto& a : kAnswers)
    if (instruction.find(a.keyword) != std::string::npos) return a;
  throw Error(stage, "the offline reasoner has no answer for \"" + instruction +
                         "\"; use a language model reasoner for other instructions");
}

} // namespace

PartDescription OfflineReasoner::describePart(const Frame&, const std::string& instruction) {
  const Answer& a = answerFor(instruction, "describe");
  return {a.description, a.partName};
}

PolicyCode OfflineReasoner::writePolicy(const std::string& instruction, const PartDescription&) {
  const Answer& a = answerFor(instruction, "plan");
  QFile f(a.policy);
  if (!f.open(QIODevice::ReadOnly))
    throw Error("plan", std::string("the embedded policy ") + a.policy + " is missing from this build");
  return {f.readAll().toStdString()};
}

} // namespace adarpg
