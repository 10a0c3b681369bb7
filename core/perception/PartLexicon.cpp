#include "core/perception/PartLexicon.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

namespace adarpg {
namespace {

using Cues = std::vector<PartCue>;

const std::map<std::string, Cues>& lexicon() {
  using C = PartCue;
  static const std::map<std::string, Cues> m = {
      {"top", {C::Top}},
      {"upper", {C::Top}},
      {"uppermost", {C::Top}},
      {"topmost", {C::Top}},
      {"highest", {C::Top}},
      {"above", {C::Top}},
      {"over", {C::Top}},
      {"atop", {C::Top}},
      {"left", {C::Left}},
      {"leftmost", {C::Left}},
      {"right", {C::Right}},
      {"rightmost", {C::Right}},
      {"bottom", {C::Bottom}},
      {"lower", {C::Bottom}},
      {"lowest", {C::Bottom}},
      {"below", {C::Bottom}},
      {"under", {C::Bottom}},
      {"underneath", {C::Bottom}},
      {"beneath", {C::Bottom}},
      {"base", {C::Bottom}},
      {"handle", {C::Elongated, C::Mounted}},
      {"lever", {C::Elongated, C::Mounted}},
      {"bar", {C::Elongated, C::Mounted}},
      {"stick", {C::Elongated}},
      {"grip", {C::Elongated, C::Mounted}},
      {"wand", {C::Elongated}},
      {"rod", {C::Elongated}},
      {"stem", {C::Elongated}},
      {"knob", {C::Compact, C::Mounted}},
      {"cap", {C::Compact}},
      {"button", {C::Compact, C::Small, C::Raised}},
      {"switch", {C::Compact, C::Small, C::Raised}},
      {"dial", {C::Compact, C::Mounted}},
      {"plug", {C::Compact}},
      {"stopper", {C::Compact}},
      {"round", {C::Compact}},
      {"circular", {C::Compact}},
      {"small", {C::Small}},
      {"little", {C::Small}},
      {"tiny", {C::Small}},
      {"short", {C::Small}},
      {"narrow", {C::Small}},
      {"thin", {C::Small}},
      {"large", {C::Large}},
      {"big", {C::Large}},
      {"wide", {C::Large}},
      {"main", {C::Large}},
      {"shade", {C::Large}},
      {"body", {C::Body}},
      {"barrel", {C::Body}},
      {"holder", {C::Body}},
      {"pot", {C::Body}},
      {"housing", {C::Body}},
      {"frame", {C::Body}},
      {"protruding", {C::Protruding}},
      {"sticks", {C::Protruding}},
      {"sticking", {C::Protruding}},
      {"projecting", {C::Protruding}},
      {"protrudes", {C::Protruding}},
      {"vertical", {C::Vertical}},
      {"upright", {C::Vertical}},
      {"horizontal", {C::Horizontal}},
      {"red", {C::Red}},
      {"orange", {C::Orange}},
      {"yellow", {C::Yellow}},
      {"green", {C::Green}},
      {"blue", {C::Blue}},
      {"purple", {C::Purple}},
      {"violet", {C::Purple}},
      {"white", {C::White}},
      {"black", {C::Black}},
      {"grey", {C::Grey}},
      {"gray", {C::Grey}},
      {"silver", {C::Grey}},
      {"dark", {C::Dark}},
      {"bright", {C::Bright}},
      {"light", {C::Bright}},
  };
  return m;
}

const std::set<std::string>& partNouns() {
  static const std::set<std::string> s = {"cap",   "lid",     "handle",  "knob", "button", "switch",
                                          "lever", "bar",     "dial",    "wand", "plug",   "latch",
                                          "grip",  "trigger", "stopper", "door", "drawer", "portafilter"};
  return s;
}
/// What a part noun says of the part when it is the target: a lid closes the object from above
/// and is much of its top, a cap closes a bottle's or a pen's top end; a drawer runs across the
/// front, and so does the handle it is pulled by.
const std::map<std::string, std::vector<PartCue>> kHeadCues = {
    {"lid", {PartCue::Top, PartCue::Large}}, {"cap", {PartCue::Top}}, {"drawer", {PartCue::Horizontal}}};
const std::set<std::string> kNegators = {"not", "ignore", "except", "instead", "excluding", "avoid", "never", "nor"};
const std::set<std::string> kPrepositions = {"of",         "on",     "at",     "in",   "to",    "from",   "with",
                                             "near",       "beside", "behind", "than", "below", "under",  "beneath",
                                             "underneath", "above",  "over",   "by",   "for",   "across", "along"};
const std::set<std::string> kClauseStarts = {"that", "which", "who", "it", "and"};
const std::set<std::string> kDeterminers = {"the", "a", "an", "this", "its", "is"};

bool isSentenceEnd(const std::string& t) { return t == "." || t == ";" || t == "!" || t == "?"; }
bool isClauseEnd(const std::string& t) { return t == "," || t == ":" || isSentenceEnd(t); }

std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::string w;
  auto flush = [&] {
    if (w.empty()) return;
    if (!lexicon().count(w) && !partNouns().count(w) && w.size() > 3 && w.back() == 's') {
      const std::string single = w.substr(0, w.size() - 1); // plural: "handles" -> "handle"
      if (lexicon().count(single) || partNouns().count(single)) w = single;
    }
    out.push_back(w);
    w.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isalpha(c))
      w += static_cast<char>(std::tolower(c));
    else if (c == '\'') { // "lamp's" -> "lamp"
      flush();
      while (i + 1 < text.size() && std::isalpha(static_cast<unsigned char>(text[i + 1]))) ++i;
    } else {
      flush();
      if (c == ',' || c == ':' || c == ';' || c == '.' || c == '!' || c == '?') out.emplace_back(1, char(c));
    }
  }
  flush();
  return out;
}

void addCues(const std::string& word, bool negated, bool reference, PartQuery& q) {
  auto it = lexicon().find(word);
  if (it == lexicon().end()) return;
  for (PartCue c : it->second) {
    if (reference && !isPlaceCue(c)) continue; // "below the round knob": the knob's shape is not the target's
    (negated ? q.negative : q.positive).push_back(c);
  }
}

} // namespace

const char* toString(PartCue c) {
  static const char* names[] = {"top",        "bottom",   "elongated",  "compact", "small",  "large",  "body",
                                "protruding", "vertical", "horizontal", "mounted", "raised", "left",   "right",
                                "red",        "orange",   "yellow",     "green",   "blue",   "purple", "white",
                                "black",      "grey",     "dark",       "bright"};
  return names[static_cast<int>(c)];
}

PartQuery parsePartQuery(const std::string& description) {
  const std::vector<std::string> t = tokens(description);
  PartQuery q;
  // Negated stretches anywhere ("Ignore the robot arm and the bottle's body.") rule things out.
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!kNegators.count(t[i])) continue;
    for (std::size_t j = i + 1; j < t.size() && !isClauseEnd(t[j]); ++j) addCues(t[j], true, false, q);
  }
  bool onBody = false; // "the handle on the pot body" (below)
  std::size_t head = t.size();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (partNouns().count(t[i])) {
      head = i;
      while (head + 1 < t.size() && partNouns().count(t[head + 1])) ++head; // "lid handle" -> handle
      break;
    }
  if (head == t.size()) { // no part noun: the cues of the whole text, if any
    for (std::size_t i = 0; i < t.size(); ++i) addCues(t[i], false, false, q);
  } else {
    q.head = t[head];
    addCues(q.head, false, false, q);
    if (auto it = kHeadCues.find(q.head); it != kHeadCues.end())
      q.positive.insert(q.positive.end(), it->second.begin(), it->second.end());
    for (std::size_t i = head; i-- > 0 && !kDeterminers.count(t[i]) && !isClauseEnd(t[i]);)
      if (!partNouns().count(t[i])) addCues(t[i], false, false, q); // "the upper lid handle"
    bool negated = false, reference = false, mounted = false;
    for (std::size_t i = head + 1; i < t.size() && !isSentenceEnd(t[i]); ++i) {
      const std::string& w = t[i];
      if (isClauseEnd(w)) {
        negated = reference = mounted = false;
        continue;
      }
      if (kNegators.count(w)) {
        negated = true, reference = false;
        continue;
      }
      if (negated) continue; // counted with the other negated stretches
      if (kClauseStarts.count(w)) reference = false;
      if (kPrepositions.count(w)) {
        addCues(w, false, false, q); // "below X" says "lower"
        reference = true;
        mounted = w == "on" || w == "to";
        continue;
      }
      // "the handle on the pot body": mounted on the body's outside, so it stands out of it.
      // Said outright, so it counts twice the plain word "protruding".
      if (reference && mounted && lexicon().count(w) &&
          std::count(lexicon().at(w).begin(), lexicon().at(w).end(), PartCue::Body) > 0) {
        q.positive.insert(q.positive.end(), 2, PartCue::Protruding);
        mounted = false;
        onBody = true;
      }
      addCues(w, false, reference, q);
    }
    // It stands out of the body's side (radially), which the camera may see in profile: its
    // standoff toward the camera from the surface around it says nothing then.
    if (onBody) q.positive.erase(std::remove(q.positive.begin(), q.positive.end(), PartCue::Mounted), q.positive.end());
  }
  // Each cue counts once however often the text says it: a part "also called" by other names
  // ("the drawer handle, also called the drawer knob, a handle") is no more mounted for it.
  // Only the body's outside said outright counts twice (above).
  const auto once = [](std::vector<PartCue>& cues, bool protrudingTwice) {
    std::map<PartCue, int> seen;
    cues.erase(
        std::remove_if(cues.begin(), cues.end(),
                       [&](PartCue c) { return ++seen[c] > (protrudingTwice && c == PartCue::Protruding ? 2 : 1); }),
        cues.end());
  };
  once(q.positive, onBody);
  once(q.negative, false);
  // A cue both wanted and ruled out ("the handle, not the fixed handles") decides nothing.
  std::set<PartCue> pos(q.positive.begin(), q.positive.end());
  q.negative.erase(std::remove_if(q.negative.begin(), q.negative.end(), [&](PartCue c) { return pos.count(c) > 0; }),
                   q.negative.end());
  return q;
}

} // namespace adarpg
