#include "sim/render/EglContext.h"
#include "core/common/Error.h"

#include <EGL/eglext.h>

#include <cstdio>
#include <mutex>
#include <string>

namespace adarpg::sim {
namespace {

std::string hex(EGLint code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(code));
  return buf;
}

[[noreturn]] void eglFail(const std::string& what, EGLint code) {
  throw Error("camera", "headless rendering: " + what + " failed (EGL error " + hex(code) + ")");
}
[[noreturn]] void eglFail(const std::string& what) { eglFail(what, eglGetError()); }

// eglInitialize/eglTerminate are not reference counted and the default display is shared by
// every renderer in the process, so the last renderer alive terminates it.
std::mutex gDisplayMutex;
int gDisplayUsers = 0;

EGLDisplay acquireDisplay() {
  std::lock_guard<std::mutex> lock(gDisplayMutex);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay)
    throw Error("camera", "headless rendering: eglGetPlatformDisplayEXT is not available (EGL "
                          "error " +
                              hex(eglGetError()) + "); install Mesa's EGL (libegl-mesa0)");
  EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY) eglFail("opening the Mesa surfaceless EGL display");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) eglFail("eglInitialize");
  ++gDisplayUsers;
  return dpy;
}

void releaseDisplay(EGLDisplay dpy) {
  std::lock_guard<std::mutex> lock(gDisplayMutex);
  if (--gDisplayUsers == 0) eglTerminate(dpy);
}

} // namespace

EglContext::EglContext() {
  display_ = acquireDisplay();
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE,
                                  EGL_OPENGL_BIT,
                                  EGL_SURFACE_TYPE,
                                  EGL_PBUFFER_BIT,
                                  EGL_RED_SIZE,
                                  8,
                                  EGL_GREEN_SIZE,
                                  8,
                                  EGL_BLUE_SIZE,
                                  8,
                                  EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display_, configAttribs, &config, 1, &count) || count < 1) {
    const EGLint err = eglGetError(); // before eglTerminate can overwrite it
    releaseDisplay(display_);
    eglFail(count < 1 && err == EGL_SUCCESS ? "finding an EGL config for desktop OpenGL"
                                            : "choosing an OpenGL EGL config",
            err);
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    const EGLint err = eglGetError();
    releaseDisplay(display_);
    eglFail("eglBindAPI(EGL_OPENGL_API)", err);
  }
  const EGLint contextAttribs[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 2, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
  if (context_ == EGL_NO_CONTEXT) {
    const EGLint err = eglGetError();
    releaseDisplay(display_);
    eglFail("creating an OpenGL 3.2 core context", err);
  }
}

EglContext::~EglContext() {
  eglDestroyContext(display_, context_);
  releaseDisplay(display_);
}

CurrentContext::CurrentContext(const EglContext& egl)
    : prevDpy_(eglGetCurrentDisplay()), prevDraw_(eglGetCurrentSurface(EGL_DRAW)),
      prevRead_(eglGetCurrentSurface(EGL_READ)), prevCtx_(eglGetCurrentContext()) {
  if (!eglMakeCurrent(egl.display(), EGL_NO_SURFACE, EGL_NO_SURFACE, egl.context()))
    eglFail("eglMakeCurrent (the renderer may be in use on another thread)");
  dpy_ = egl.display();
}

CurrentContext::~CurrentContext() {
  if (prevCtx_ != EGL_NO_CONTEXT && prevDpy_ != EGL_NO_DISPLAY)
    eglMakeCurrent(prevDpy_, prevDraw_, prevRead_, prevCtx_);
  else
    eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

} // namespace adarpg::sim
