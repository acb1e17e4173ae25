#include "viewer/gl/context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <stdexcept>

#include "core/errors.h"
#include "viewer/gl/debug_output.h"

namespace wedge::viewer {

namespace {

// Mesa's surfaceless platform first (llvmpipe and Mesa GPU drivers); else each EGL device
// (EGL_EXT_platform_device), which is how NVIDIA's driver renders without a display.
// WEDGE_EGL_PLATFORM=surfaceless or =device picks one.
EGLDisplay open_display(std::string& platform) {
  const char* forced = std::getenv("WEDGE_EGL_PLATFORM");
  const std::string choice = forced != nullptr ? forced : "";
  if (!choice.empty() && choice != "surfaceless" && choice != "device")
    throw UsageError("WEDGE_EGL_PLATFORM=" + choice + ": expected surfaceless or device");
  EGLint major = 0, minor = 0;
  if (choice != "device") {
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor)) {
      platform = "surfaceless";
      return display;
    }
  }
  if (choice != "surfaceless" &&
      epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration")) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    eglQueryDevicesEXT(16, devices, &count);
    for (EGLint d = 0; d < count; ++d) {
      EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[d], nullptr);
      if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor)) {
        platform = "device " + std::to_string(d);
        return display;
      }
    }
  }
  throw GraphicsError(
      "EGL: no surfaceless display and no usable EGL device (is Mesa's libegl-mesa0, or a GPU "
      "driver's EGL, installed?)");
}

}  // namespace

HeadlessContext::HeadlessContext() {
  EGLDisplay display = open_display(platform_);
  if (!eglBindAPI(EGL_OPENGL_API)) throw GraphicsError("EGL: desktop OpenGL is not available");
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  eglChooseConfig(display, config_attributes, &config, 1, &configs);
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       4,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       5,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_CONTEXT_OPENGL_DEBUG,
                                       gl_debug_requested() ? EGL_TRUE : EGL_FALSE,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, configs > 0 ? config : EGL_NO_CONFIG_KHR,
                                        EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    throw GraphicsError("EGL: could not create an OpenGL 4.5 core context");
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    throw GraphicsError("EGL: could not make the context current without a surface");
  }
  display_ = display;
  context_ = context;
  if (gl_debug_requested()) capture_gl_errors();
}

HeadlessContext::~HeadlessContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

std::string HeadlessContext::renderer() const {
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace wedge::viewer
