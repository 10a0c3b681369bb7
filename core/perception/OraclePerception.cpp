#include "core/perception/OraclePerception.h"
#include "core/common/Error.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace adarpg {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string partOf(const std::string& labelName) {
  auto slash = labelName.find('/');
  return slash == std::string::npos ? labelName : labelName.substr(slash + 1);
}

// Lower-case words separated by single spaces, with a space at each end for whole-word search;
// '_' separates words, so a link name reads as words.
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

std::string labelOf(const DeclaredPart& d) { return partLabel(d.link, d.region); }

Box boxOf(const Frame& frame, std::int32_t id, const std::string& phrase) {
  int x0 = frame.width, y0 = frame.height, x1 = -1, y1 = -1;
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u)
      if (frame.linkIds[static_cast<std::size_t>(v) * frame.width + u] == id) {
        x0 = std::min(x0, u);
        y0 = std::min(y0, v);
        x1 = std::max(x1, u);
        y1 = std::max(y1, v);
      }
  Box b;
  if (x1 < 0) return b; // declared but not visible from this camera
  b.x0 = x0;
  b.y0 = y0;
  b.x1 = x1 + 1;
  b.y1 = y1 + 1;
  b.score = 1.0;
  b.phrase = phrase;
  return b;
}

} // namespace

int OracleGrounder::namedPart(const std::string& text, const std::vector<DeclaredPart>& parts) {
  const std::string t = words(text);
  int best = -1;
  std::size_t bestPos = std::string::npos, bestLength = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::vector<std::string> phrases = parts[i].aliases;
    phrases.push_back(parts[i].name);
    phrases.push_back(parts[i].kind);
    phrases.push_back(parts[i].link);
    for (const auto& phrase : phrases) {
      const std::string w = words(phrase);
      if (w.size() <= 2) continue; // no words at all
      const auto pos = t.find(w);
      if (pos != std::string::npos && (pos < bestPos || (pos == bestPos && w.size() > bestLength))) {
        bestPos = pos;
        bestLength = w.size();
        best = int(i);
      }
    }
  }
  return best;
}

std::vector<Box> OracleGrounder::ground(const Frame& frame, const std::string& text) {
  if (!frame.hasGroundTruth())
    throw Error("ground", "the oracle grounder needs simulator link ids, and this frame has none");
  if (!parts_.empty()) {
    const int k = namedPart(text, parts_);
    // A part that is a region of its link (a drawer's handle) is grounded by the region's label.
    std::string link = k < 0 ? std::string() : labelOf(parts_[std::size_t(k)]);
    // The object's other links ("the body of the bottle") may be named too, when the text names
    // them before any declared part; scene fixtures (the table) never are: only links of the
    // object that declares the parts count.
    std::string object;
    for (const auto& l : frame.labels)
      for (const auto& d : parts_)
        if (partOf(l.name) == labelOf(d) && l.name.rfind("arm/", 0) != 0) object = l.name.substr(0, l.name.find('/'));
    const std::string t = words(text);
    std::size_t linkPos = link.empty() ? std::string::npos : std::string::npos;
    if (!link.empty()) {
      const auto& d = parts_[std::size_t(k)];
      std::vector<std::string> phrases = d.aliases;
      phrases.push_back(d.name);
      phrases.push_back(d.kind);
      phrases.push_back(d.link);
      for (const auto& phrase : phrases)
        if (const std::string w = words(phrase); w.size() > 2) linkPos = std::min(linkPos, t.find(w));
    }
    for (const auto& l : frame.labels) {
      if (object.empty() || l.name.rfind(object + "/", 0) != 0) continue;
      const std::string w = words(partOf(l.name));
      const auto pos = w.size() > 2 ? t.find(w) : std::string::npos;
      if (pos < linkPos) {
        linkPos = pos;
        link = partOf(l.name);
      }
    }
    if (link.empty()) return {};
    for (const auto& l : frame.labels) {
      if (l.name.rfind("arm/", 0) == 0 || partOf(l.name) != link) continue;
      const Box b = boxOf(frame, l.id, link);
      if (b.area() > 0) return {b};
    }
    return {};
  }
  const std::string t = lower(text);
  // The earliest-mentioned declared part wins: "the cap, not the body" means the cap; of
  // names found at the same place the longest: "the door handle" is the handle, not the door.
  const LinkLabel* best = nullptr;
  std::size_t bestPos = std::string::npos, bestLength = 0;
  for (const auto& l : frame.labels) {
    if (l.name.rfind("arm/", 0) == 0) continue; // the robot is never the target
    std::string part = lower(partOf(l.name));
    std::replace(part.begin(), part.end(), '_', ' ');
    auto pos = t.find(part);
    if (pos != std::string::npos && (pos < bestPos || (pos == bestPos && part.size() > bestLength))) {
      bestPos = pos;
      bestLength = part.size();
      best = &l;
    }
  }
  if (!best) return {};
  const Box b = boxOf(frame, best->id, partOf(best->name));
  if (!(b.area() > 0)) return {};
  return {b};
}

Mask OracleSegmenter::segment(const Frame& frame, const Box& box) {
  if (!frame.hasGroundTruth())
    throw Error("segment", "the oracle segmenter needs simulator link ids, and this frame has none");
  const int x0 = std::max(0, static_cast<int>(box.x0)), y0 = std::max(0, static_cast<int>(box.y0));
  const int x1 = std::min(frame.width, static_cast<int>(box.x1));
  const int y1 = std::min(frame.height, static_cast<int>(box.y1));
  std::map<std::int32_t, std::size_t> votes;
  for (int v = y0; v < y1; ++v)
    for (int u = x0; u < x1; ++u) {
      auto id = frame.linkIds[static_cast<std::size_t>(v) * frame.width + u];
      if (id >= 0) ++votes[id];
    }
  Mask m;
  m.width = frame.width;
  m.height = frame.height;
  m.data.assign(static_cast<std::size_t>(frame.width) * frame.height, 0);
  if (votes.empty()) return m;
  // The link the box was grounded on, when its phrase names one inside the box (a thin
  // diagonal handle covers less of its box than the table behind it); else the majority.
  auto target = std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) {
                  return a.second < b.second;
                })->first;
  for (const auto& l : frame.labels)
    if (!box.phrase.empty() && partOf(l.name) == box.phrase && votes.count(l.id)) target = l.id;
  for (int v = y0; v < y1; ++v)
    for (int u = x0; u < x1; ++u) {
      auto i = static_cast<std::size_t>(v) * frame.width + u;
      if (frame.linkIds[i] == target) m.data[i] = 1;
    }
  m.score = 1.0;
  return m;
}

} // namespace adarpg
