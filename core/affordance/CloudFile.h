#pragma once
/// Part clouds from files a person has at hand: a PLY (a record folder's part_cloud.ply, a
/// dataset part, a scan) or a PCD, read through PCL.
#include "core/geometry/PartCloud.h"

#include <string>

namespace adarpg {

/// Reads `path` (.ply or .pcd; a folder: a record folder's part_cloud.ply) with its normals
/// when it has them (estimated otherwise, as the lift stage does) and the camera position a
/// record's PLY keeps in its "comment viewpoint x y z" line. Throws adarpg::Error("annotate", ...) naming the file for a missing or
/// unreadable file, another extension, a header PCL would misread, or no points. NaN points
/// are kept for checkAnnotationCloud() to name.
PartCloud readCloudFile(const std::string& path);

} // namespace adarpg
