#pragma once
/// A part set on disk (PartDataset.h) as a person grows and reviews it: parts added one at a
/// time, corrected in place or removed, and every entry listed with what is wrong with it.
/// Each change writes its files to temporary names and renames them, and index.json last, so
/// that a change cut short leaves the set as it was.
#include "core/affordance/LabelledPart.h"

#include <map>
#include <string>
#include <vector>

namespace adarpg {

/// One entry of a part set as listed: its JSON file's name, what it is, and why it does not
/// load (empty when it does).
struct DatasetEntry {
  std::string json; ///< file name inside the folder, e.g. "0007.json"
  std::string category;
  std::string kind;
  std::string source;
  std::size_t points = 0;
  std::size_t positives = 0;
  bool manual = false; ///< annotated by a person (box face or brush kept)
  std::string error;
};

/// Every entry of `dir` (index.json's, or every .json beside a .ply), each loaded to count its
/// points and labels; an entry that fails says why in `error` and the others still list.
/// Throws adarpg::Error("dataset", ...) when the folder is missing or its index is unreadable.
std::vector<DatasetEntry> listDataset(const std::string& dir);

/// Adds `part` to the set in `dir` (created if needed) under the next free number; returns the
/// JSON file's name. Throws adarpg::Error("dataset", ...) naming the folder or file when the
/// folder is not writable or its index is corrupt; nothing is left half-written.
std::string appendPart(const std::string& dir, const LabelledPart& part);

/// Replaces the part of `dir` whose JSON is `json` (a name index.json lists) by `part`.
void replacePart(const std::string& dir, const std::string& json, const LabelledPart& part);

/// Removes the part `json` from index.json, then its files.
void removePart(const std::string& dir, const std::string& json);

/// Parts per category of the entries that load.
std::map<std::string, int> categoryCounts(const std::vector<DatasetEntry>& entries);

} // namespace adarpg
