#pragma once
/// The headless OpenGL context the offscreen renderer draws in: Mesa's surfaceless EGL
/// platform (no X server, no window surface). Internal to sim/render.
#include <EGL/egl.h>

namespace adarpg::sim {

/// An OpenGL 3.2 core context on the process's surfaceless display. The display is shared by
/// every context and terminated when the last one goes.
class EglContext {
public:
  /// Throws adarpg::Error("camera", ...) with the EGL error when no context can be made.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  EGLDisplay display() const { return display_; }
  EGLContext context() const { return context_; }

private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

/// Makes the renderer's context current on the calling thread and puts back whatever EGL
/// context that thread had before (normally none), also when rendering throws.
class CurrentContext {
public:
  /// Throws adarpg::Error("camera", ...) when the context is current on another thread.
  explicit CurrentContext(const EglContext& egl);
  ~CurrentContext();
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;

private:
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLDisplay prevDpy_;
  EGLSurface prevDraw_, prevRead_;
  EGLContext prevCtx_;
};

} // namespace adarpg::sim
