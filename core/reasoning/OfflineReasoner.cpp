#include "core/reasoning/OfflineReasoner.h"
#include "core/common/Error.h"

#include <QFile>

#include <cctype>
#include <initializer_list>

namespace adarpg {
namespace {

struct Answer {
  const char* task;
  const char* noun;        // matched as whole words; '_' in the instruction counts as a space
  const char* description; // what a model would say: scene, the part, what to ignore
  const char* partName;
};

// Specific objects come before generic ones, so "the microwave door" is the microwave.
const Answer kAnswers[] = {
    {"pressure_cooker", "pressure cooker",
     "A pressure cooker stands on a table, with a robot arm beside it. The functional part is the "
     "lid handle: the upper, movable handle on top of the lid, not the fixed handles on the pot body. "
     "The lid is turned by this handle until it unlocks and is then lifted off.",
     "lid handle"},
    {"coffee_machine", "coffee machine",
     "An espresso coffee machine stands on a table, with a robot arm beside it. The functional part is "
     "the portafilter handle that sticks out below the brew head, not the steam wand or the buttons. "
     "It is turned sideways until it releases and then pulled down and out.",
     "portafilter handle"},
    {"microwave", "microwave",
     "A microwave oven stands on a table, with a robot arm beside it. The functional part is the "
     "handle on the front of the door, the vertical bar at the door's free edge; the round release "
     "button on the control panel beside it may have to be pressed first.",
     "door handle"},
    {"safe", "safe",
     "A small safe stands on a table, with a robot arm beside it. The functional part is the handle "
     "on the safe's door, the lever below the round dial knob, not the knob itself. If the door is "
     "locked, the knob above the handle has to be turned first.",
     "handle"},
    {"lamp", "lamp",
     "A table lamp stands on a table, with a robot arm beside it. The functional part is the switch on "
     "the lamp's base, the small button or knob, not the shade or the stem. Ignore the robot arm.",
     "switch"},
    {"window", "window",
     "A window stands in front of the robot arm. The functional part is the handle of the window, the "
     "short lever or knob at the edge of the sash, not the frame or the glass. It has to be turned before the "
     "sash can be swung open.",
     "window handle"},
    {"bottle", "bottle",
     "A bottle stands upright on a table, with a robot arm beside it. The functional part is the screw "
     "cap on top of the bottle: it has to be turned until it comes loose and then lifted off. Ignore the "
     "robot arm and the bottle's body.",
     "cap"},
    {"pen", "pen",
     "A pen stands upright on a table, with a robot arm beside it. The functional part is the cap on "
     "the top end of the pen, slightly wider than the barrel it covers, not the barrel or the holder "
     "below it. It may need a turn before it slides off.",
     "cap"},
    {"door", "door",
     "The functional part is the lever handle of the closed door in front of the robot arm: the "
     "horizontal bar near the door's free edge, not the hinges or the frame. It is turned to free the "
     "latch, and then the door is pulled open.",
     "door handle"},
};

const char* const kOrder[] = {"bottle",    "pen", "pressure_cooker", "coffee_machine", "window", "door", "lamp",
                              "microwave", "safe"};

// Lower-case words separated by single spaces, with a space at each end for whole-word search.
std::string words(const std::string& text) {
  std::string out = " ";
  for (unsigned char c : text) {
    if (std::isalnum(c))
      out += static_cast<char>(std::tolower(c));
    else if (out.back() != ' ')
      out += ' ';
  }
  if (out.back() != ' ') out += ' ';
  return out;
}

const Answer* find(const std::string& instruction) {
  const std::string w = words(instruction);
  for (const auto& a : kAnswers)
    if (w.find(" " + std::string(a.noun) + " ") != std::string::npos) return &a;
  return nullptr;
}

const Answer* byTask(const std::string& task) {
  for (const auto& a : kAnswers)
    if (task == a.task) return &a;
  return nullptr;
}

std::string readPolicy(const std::string& name) {
  const QString path = QStringLiteral(":/policies/%1.py").arg(QString::fromStdString(name));
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw Error("plan", "the embedded policy " + path.toStdString() + " is missing from this build");
  return f.readAll().toStdString();
}

// A Python string literal of plain text (the policy language has no escapes to worry about
// beyond quotes and backslashes, which part names do not need).
std::string pyText(const std::string& text) {
  std::string out = "\"";
  for (char c : text)
    if (c != '"' && c != '\\' && c != '\n') out += c;
  return out + "\"";
}

const char kSceneBegin[] = "# --- scene: written for the object in front of the robot ---";
const char kSceneEnd[] = "# --- end of scene ---";

} // namespace

int OfflineReasoner::namedPart(const std::string& instruction, const std::vector<DeclaredPart>& parts) {
  if (parts.empty()) return -1;
  int best = 0;
  std::size_t bestLength = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::size_t length = words(namingPhrase(instruction, parts[i])).size();
    if (length > 2 && length > bestLength) best = int(i), bestLength = length;
  }
  return best;
}

std::string OfflineReasoner::namingPhrase(const std::string& instruction, const DeclaredPart& part) {
  const std::string w = words(instruction);
  std::vector<std::string> phrases = part.aliases;
  phrases.push_back(part.name);
  phrases.push_back(part.kind);
  std::string best;
  std::size_t bestLength = 0;
  for (const auto& p : phrases) {
    const std::string pw = words(p);
    if (pw.size() > 2 && pw.size() > bestLength && w.find(pw) != std::string::npos) best = p, bestLength = pw.size();
  }
  return best;
}

std::string OfflineReasoner::partLabel(const DeclaredPart& part) { return part.name.empty() ? part.kind : part.name; }

void OfflineReasoner::setScene(const std::string& task, const std::vector<DeclaredPart>& parts) {
  sceneSet_ = true;
  sceneTask_ = task;
  parts_ = parts;
}

std::string OfflineReasoner::answerTask(const std::string& instruction) const {
  // A scene that names no known task and declares no parts (a captured frame, a robot without a
  // model of the object) says nothing beyond the instruction: answer by the instruction.
  if (!sceneSet_ || (!byTask(sceneTask_) && parts_.empty())) return taskOf(instruction);
  return byTask(sceneTask_) ? sceneTask_ : std::string();
}

std::string OfflineReasoner::taskOf(const std::string& instruction) {
  const Answer* a = find(instruction);
  return a ? a->task : std::string();
}

std::vector<std::string> OfflineReasoner::tasks() { return {std::begin(kOrder), std::end(kOrder)}; }

PartDescription OfflineReasoner::describePart(const Frame&, const std::string& instruction) {
  const std::string task = answerTask(instruction);
  if (!task.empty()) {
    const Answer& a = *byTask(task);
    return {a.description, a.partName};
  }
  const int k = namedPart(instruction, parts_);
  if (k < 0)
    throw Error("describe", "the offline reasoner has no answer for \"" + instruction + "\"" +
                                (sceneSet_ ? " (the scene declares no functional part to describe)"
                                           : " (it knows bottle, pen, pressure cooker, coffee machine, window, door, "
                                             "lamp, microwave and safe)") +
                                "; use --reasoner openai for other instructions");
  // What a model would say from the image: the part first (a grounder takes the earliest
  // part it recognises), then the others that may hold its mechanism.
  const DeclaredPart& p = parts_[std::size_t(k)];
  const std::string label = partLabel(p);
  // By the words the instruction used when they hold its name and say more ("the top drawer"
  // for a drawer), and by the other words a person uses for it, which may tell it from its
  // neighbours ("also called the top right drawer").
  const std::string said = namingPhrase(instruction, p);
  const bool saysMore = words(said).size() > words(label).size() && words(said).find(words(label)) != std::string::npos;
  const std::string called = saysMore ? said : label;
  std::string text = "The functional part is the " + called;
  std::string also;
  for (const std::string& a : p.aliases)
    if (words(a) != words(called) && words(a) != words(p.kind)) also += (also.empty() ? "the " : " or the ") + a;
  if (!also.empty()) text += ", also called " + also + (label != p.kind ? "" : ",");
  if (label != p.kind) text += ", a " + p.kind + ",";
  text += " of the object in front of the robot arm, not the object's body or the table.";
  std::string others;
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (int(i) != k && partLabel(parts_[i]) != label)
      others += (others.empty() ? "the " : " or the ") + partLabel(parts_[i]);
  if (!others.empty()) text += " It may be held by a lock that " + others + " releases.";
  return {text, label};
}

std::string OfflineReasoner::goalOf(const std::string& instruction) {
  const std::string w = words(instruction);
  const auto says = [&](std::initializer_list<const char*> verbs) {
    for (const char* v : verbs)
      if (w.find(std::string(" ") + v + " ") != std::string::npos) return true;
    return false;
  };
  const bool turn = says({"turn", "rotate", "twist", "swing", "swivel", "flip"});
  const bool move = says({"open", "close", "shut", "pull", "push", "press", "lift", "raise", "slide", "unscrew",
                          "unlock", "remove", "take"});
  return turn && !move ? "turn" : "open";
}

PolicyCode OfflineReasoner::writePolicy(const std::string& instruction, const PartDescription& part) {
  const std::string task = answerTask(instruction);
  if (!task.empty()) return {readPolicy(task), "task:" + task};
  if (parts_.empty())
    throw Error("plan", "the offline reasoner has no answer for \"" + instruction + "\"" +
                            (sceneSet_ ? " (the scene declares no functional part)" : "") +
                            "; use --reasoner openai for other instructions");
  const int k = namedPart(instruction, parts_);
  const DeclaredPart& target = parts_[std::size_t(k)];
  // The general policy with its scene block written for these parts: the target's kind picks
  // the order of the strategies it tries, the other parts are the locks it may try to release.
  std::string scene = std::string(kSceneBegin) + "\n";
  scene += "PART = " + pyText(part.partName.empty() ? partLabel(target) : part.partName) + "\n";
  scene += "KIND = " + pyText(target.kind) + "\n";
  scene += "GOAL = " + pyText(goalOf(instruction)) + "\n";
  std::string others;
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (int(i) != k && partLabel(parts_[i]) != partLabel(target))
      others += (others.empty() ? "" : ", ") + std::string("[") + pyText("the " + partLabel(parts_[i])) + ", " +
                pyText(parts_[i].kind) + "]";
  scene += "OTHER_PARTS = [" + others + "]\n";
  scene += std::string(kSceneEnd) + "\n";
  std::string code = readPolicy("general");
  const auto b = code.find(kSceneBegin), e = code.find(kSceneEnd);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw Error("plan", "the embedded policy :/policies/general.py has no scene block");
  code.replace(b, e + std::string(kSceneEnd).size() + 1 - b, scene);
  return {code, "general"};
}

} // namespace adarpg
