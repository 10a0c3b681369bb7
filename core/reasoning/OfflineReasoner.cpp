#include "core/reasoning/OfflineReasoner.h"
#include "core/common/Error.h"

#include <QFile>

#include <cctype>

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

const Answer& answerFor(const std::string& instruction, const char* stage) {
  if (const Answer* a = find(instruction)) return *a;
  throw Error(stage, "the offline reasoner has no answer for \"" + instruction +
                         "\" (it knows bottle, pen, pressure cooker, coffee machine, window, door, lamp, "
                         "microwave and safe); use --reasoner openai for other instructions");
}

} // namespace

std::string OfflineReasoner::taskOf(const std::string& instruction) {
  const Answer* a = find(instruction);
  return a ? a->task : std::string();
}

std::vector<std::string> OfflineReasoner::tasks() { return {std::begin(kOrder), std::end(kOrder)}; }

PartDescription OfflineReasoner::describePart(const Frame&, const std::string& instruction) {
  const Answer& a = answerFor(instruction, "describe");
  return {a.description, a.partName};
}

PolicyCode OfflineReasoner::writePolicy(const std::string& instruction, const PartDescription&) {
  const Answer& a = answerFor(instruction, "plan");
  const QString path = QStringLiteral(":/policies/%1.py").arg(QString::fromLatin1(a.task));
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw Error("plan", "the embedded policy " + path.toStdString() + " is missing from this build");
  return {f.readAll().toStdString()};
}

} // namespace adarpg
