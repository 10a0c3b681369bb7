#include "sim/objects/FieldCheck.h"

#include <algorithm>
#include <vector>

namespace adarpg::sim {
namespace {

/// Levenshtein distance: a swapped, missing or extra letter each count one.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

} // namespace

std::string nearestName(const std::string& name, std::initializer_list<const char*> known) {
  std::string best;
  std::size_t bestDistance = 3; // farther than two edits is another word, not a slip
  for (const char* k : known) {
    const std::size_t d = editDistance(name, k);
    if (d < bestDistance) {
      bestDistance = d;
      best = k;
    }
  }
  return best;
}

void checkKnownFields(const ObjectReader& rd, const Json& obj, const std::string& field,
                      std::initializer_list<const char*> known) {
  if (!obj.is_object()) return;
  for (const auto& [key, value] : obj.items()) {
    (void)value;
    if (std::any_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) continue;
    std::string list;
    for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
    const std::string near = nearestName(key, known);
    const std::string where = field == "(document)" ? key : field + "." + key;
    rd.fail(where, "unknown field" + (near.empty() ? std::string() : " (did you mean '" + near + "'?)") +
                       "; known here: " + list);
  }
}

} // namespace adarpg::sim
