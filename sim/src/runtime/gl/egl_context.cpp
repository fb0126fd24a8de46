// EGL backend of GlContext (headless, no surface): for machines with a GPU driver or Mesa's EGL.
// Selected with -DICUB_TWIN_GL_BACKEND=EGL (links libEGL and glvnd's libOpenGL).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <string>

#include "common/error.hpp"
#include "sim/runtime/gl_context.hpp"

namespace icub::sim {

struct GlContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

// A headless display: a GPU through EGL_EXT_platform_device (e.g. NVIDIA without X), else Mesa's
// surfaceless platform (llvmpipe or a DRM driver), else the default display (needs X/Wayland).
EGLDisplay open_headless_display() {
  const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::string client = extensions != nullptr ? extensions : "";
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display != nullptr &&
      client.find("EGL_EXT_platform_device") != std::string::npos) {
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (query_devices != nullptr && query_devices(8, devices, &count)) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
      }
    }
  }
  if (get_platform_display != nullptr &&
      client.find("EGL_MESA_platform_surfaceless") != std::string::npos) {
    EGLDisplay display =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
  }
  EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
  throw Error(
      "EGL found no headless display (tried EGL devices, Mesa's surfaceless platform and the "
      "default display); build with -DICUB_TWIN_GL_BACKEND=OSMESA on machines without EGL");
}

}  // namespace

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  impl_->display = open_headless_display();
  // MuJoCo renders into its own framebuffer object, so no surface is needed (the context is
  // made current with EGL_NO_SURFACE, EGL_KHR_surfaceless_context); a pbuffer-capable config is
  // what every headless platform offers.
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_DEPTH_SIZE,
                                      24,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(impl_->display, config_attributes, &config, 1, &count) || count < 1) {
    eglTerminate(impl_->display);
    throw Error("eglChooseConfig found no 8-bit RGB, 24-bit depth OpenGL configuration");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(impl_->display);
    throw Error("eglBindAPI(EGL_OPENGL_API) failed: this EGL has no desktop OpenGL");
  }
  impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, nullptr);
  if (impl_->context == EGL_NO_CONTEXT) {
    eglTerminate(impl_->display);
    throw Error("eglCreateContext failed");
  }
  make_current();
}

GlContext::~GlContext() {
  if (impl_->context != EGL_NO_CONTEXT) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
  }
  if (impl_->display != EGL_NO_DISPLAY) eglTerminate(impl_->display);
}

void GlContext::make_current() {
  if (eglGetCurrentContext() == impl_->context) return;  // already current: nothing to do
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context)) {
    throw Error("eglMakeCurrent failed");
  }
}

const char* GlContext::backend_name() {
  return "EGL";
}

std::string GlContext::renderer() const {
  const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return text != nullptr ? text : "unknown";
}

}  // namespace icub::sim
