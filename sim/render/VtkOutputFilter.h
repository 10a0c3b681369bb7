#pragma once
/// VTK's messages from the headless renderer, less the harmless GLEW complaint Debian's VTK
/// makes on every render with an external EGL context. Internal to sim/render.

class vtkObject;

namespace adarpg::sim {

/// Replaces VTK's stock output window (once per process) with one that drops the GLEW
/// message; an application that installed its own window keeps it.
void installOutputFilter();

/// vtkCallbackCommand callback for a render window's ErrorEvent: with VTK's logger enabled,
/// an error without an observer goes to the logger's stderr sink and never through the output
/// window; observing the window's errors routes them to the output window instead, minus the
/// GLEW noise.
void onWindowError(vtkObject* caller, unsigned long event, void* clientData, void* callData);

} // namespace adarpg::sim
