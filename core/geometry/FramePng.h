#pragma once
/// The colour image of a frame as PNG bytes, for backends that send the picture to a server.
#include "core/geometry/Camera.h"

#include <string>

namespace adarpg {

/// PNG encoding of `frame.rgb`. Throws adarpg::Error(stage, ...) when the frame holds no colour
/// image of its size or the encoding fails.
std::string framePng(const Frame& frame, const std::string& stage);

} // namespace adarpg
