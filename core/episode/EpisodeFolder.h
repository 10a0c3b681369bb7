#pragma once
/// An episode record as a folder on disk, written atomically and read back.
///
/// Layout: manifest.json (episodeJson), rgb.png, depth.png (16-bit millimetres), mask.png,
/// overlay.png (the image with the mask tinted and every box outlined, the chosen one
/// thickest), part_cloud.ply (points, normals, affordance scores), policy.py,
/// texts/NN_<stage>_sent.txt and _received.txt (prompts and replies), and for every part
/// the policy named mid-episode parts/NN_{rgb,mask,overlay}.png and parts/NN_cloud.ply.
#include "core/episode/Episode.h"

#include <string>

class QImage;

namespace adarpg {

/// Writes the whole folder under a temporary sibling name, then renames it to `dir`; an
/// existing `dir` is replaced only once the new one is complete. Throws
/// adarpg::Error("record", ...) naming the file on failure.
void writeEpisodeFolder(const EpisodeRecord& rec, const std::string& dir);

/// Reads manifest.json and the images, mask and part cloud back. A missing image is left
/// empty; a missing or corrupt manifest throws adarpg::Error("record", ...) naming it.
EpisodeRecord readEpisodeFolder(const std::string& dir);

/// The camera image with `mask` tinted and `boxes` outlined (the first, the one used, in
/// green and thicker). Empty when the frame has no image.
QImage overlayImage(const Frame& frame, const std::vector<Box>& boxes, const Mask& mask);

} // namespace adarpg
