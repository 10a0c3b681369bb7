#pragma once
/// Measurement of the affordance view's frame time: a synthetic scored part cloud of a given
/// size, rendered frame after frame while the camera orbits (adarpg-console
/// --bench-affordance-view N). Needs a display with OpenGL 3.2.
#include <QJsonObject>

namespace adarpg::widgets {

/// Shows an AffordanceView with `points` points, renders `frames` frames and returns
/// {"points", "frames", "mean_ms", "median_ms", "max_ms", "gl_renderer"}; {"error": ...}
/// when there is no OpenGL.
QJsonObject benchAffordanceView(int points, int frames);

} // namespace adarpg::widgets
