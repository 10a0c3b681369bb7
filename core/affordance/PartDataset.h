#pragma once
/// The on-disk form of a labelled part set (D_pa), one pair of files per part:
///   NNNN.ply   binary PLY: x y z, normal_x normal_y normal_z, and `label`
///              (1 on the part's own points; 0 on object-body points of whole-object clouds)
///   NNNN.json  {"category", "kind", "source", "whole_object": bool,
///               "box": {"pose": [16 numbers, column-major 4x4, box frame to world],
///                       "min": [x,y,z], "max": [x,y,z]},           (box frame, metres)
///               "surface": {"normal": [x,y,z], "offset": d},        (world frame, n.x == d)
///               "viewpoint": [x,y,z],      (optional: the camera's world position)
///               "positives": [point indices with r_i = 1],         (optional)
///               "annotation": {"face": -1|0-5, "added": [...], "removed": [...]}} (optional:
///                             the box face chosen as surface, the brush's forced points)
/// plus index.json listing the pairs. A part exported from PartNet-Mobility or captured on a
/// sensor needs only the PLY (xyz; normals optional) and the JSON's box and surface: without
/// "positives" the loader labels it with the annotation algorithm. Without "viewpoint" the
/// model sees the cloud in the world's own yaw (ViewFrame.h), which a captured part should
/// not lack.
#include "core/affordance/LabelledPart.h"

#include <string>
#include <vector>

namespace adarpg {

/// Writes every part and index.json into `dir` (created if needed); every file goes to a
/// temporary name first and is renamed. Throws adarpg::Error("dataset", ...) naming the file.
void saveDataset(const std::string& dir, const std::vector<LabelledPart>& parts, const std::string& note = "");

/// Writes one part as `dir`/`base`.ply and .json, each to a temporary name and renamed.
/// Throws adarpg::Error("dataset", ...) naming the file.
void writePartFiles(const std::string& dir, const std::string& base, const LabelledPart& part);

/// Refuses, naming the file, a PLY whose header PCL would misread (LoadPart's checks).
void checkPlyFile(const std::string& plyPath);

/// One part from its JSON file (the PLY beside it has the same base name). Throws
/// adarpg::Error("dataset", ...) naming the file for a missing file, bad JSON, a missing
/// field, a cloud with no points or NaNs, or indices out of range.
LabelledPart loadPart(const std::string& jsonPath);

/// Every part listed in `dir`/index.json, or every *.json beside a .ply when there is no index.
std::vector<LabelledPart> loadDataset(const std::string& dir);

} // namespace adarpg
