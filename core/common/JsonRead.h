#pragma once
/// Parsing JSON that may be hostile: a document nested thousands deep makes every recursive
/// walk over the value (copying, dumping, comparing, the readers' own) overflow the stack, so
/// the nesting depth is measured before nlohmann::json builds anything.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace adarpg {

/// Far deeper than any document the project writes or reads (records nest about 6 deep).
constexpr std::size_t kMaxJsonDepth = 512;

/// The deepest nesting of arrays and objects in `text`, counted outside strings (escapes
/// respected); the scan stops, returning maxDepth + 1, at the first byte beyond `maxDepth`, whose
/// offset goes to `*at` when given.
std::size_t jsonNestingDepth(std::string_view text, std::size_t maxDepth = kMaxJsonDepth, std::size_t* at = nullptr);

/// Json::parse(text), refusing first a document nested deeper than kMaxJsonDepth with the
/// Json::parse_error that a malformed document raises, so that a caller's handling of bad JSON
/// covers it: "... parse error at byte N: nested deeper than 512 levels".
template <class Json = nlohmann::json> Json parseJson(std::string_view text) {
  std::size_t at = 0;
  if (jsonNestingDepth(text, kMaxJsonDepth, &at) > kMaxJsonDepth)
    throw Json::parse_error::create(101, at + 1, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels", nullptr);
  return Json::parse(text);
}

/// As parseJson(), but a malformed or too deeply nested document gives a discarded value
/// (Json::is_discarded()) instead of an exception, as Json::parse(text, nullptr, false) does.
template <class Json = nlohmann::json> Json parseJsonOrDiscarded(std::string_view text) {
  if (jsonNestingDepth(text) > kMaxJsonDepth) return Json(Json::value_t::discarded);
  return Json::parse(text, nullptr, false);
}

} // namespace adarpg
