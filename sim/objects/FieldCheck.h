#pragma once
/// Refuses fields an object file does not know, so that a misspelling ("scal") is an error
/// naming the file and the field, not a silently ignored setting. Internal to sim/objects.
#include "sim/objects/ObjectReader.h"

#include <initializer_list>
#include <string>

namespace adarpg::sim {

/// Fails through `rd` naming `field`.<key> when `obj` (a JSON object) has a key outside
/// `known`; the message suggests the nearest known key when it is a likely misspelling.
void checkKnownFields(const ObjectReader& rd, const Json& obj, const std::string& field,
                      std::initializer_list<const char*> known);

/// The known name closest to `name` within two edits, or empty.
std::string nearestName(const std::string& name, std::initializer_list<const char*> known);

} // namespace adarpg::sim
