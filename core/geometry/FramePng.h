#pragma once
/// The colour image of a frame as PNG bytes, for backends that send the picture to a server,
/// and the bounded decoding of PNG bytes that come from a file or a server.
#include "core/geometry/Camera.h"

#include <string>

class QByteArray;
class QImage;

namespace adarpg {

/// PNG encoding of `frame.rgb`. Throws adarpg::Error(stage, ...) when the frame holds no colour
/// image of its size or the encoding fails.
std::string framePng(const Frame& frame, const std::string& stage);

/// The largest image side decoded: a PNG header may claim 2^31 pixels a side, which decoding
/// would try to allocate.
constexpr int kMaxImageSide = 16384;

/// Decodes PNG `bytes` into `*image`. The size the header claims is checked before decoding:
/// over kMaxImageSide a side, or other than `expectedWidth` x `expectedHeight` when those are
/// positive, refuses the image. Returns why it was refused ("is 9x9, expected 4x4", "is not a
/// PNG image"), empty when `*image` holds it.
std::string decodePng(const QByteArray& bytes, QImage* image, int expectedWidth = 0, int expectedHeight = 0);

} // namespace adarpg
