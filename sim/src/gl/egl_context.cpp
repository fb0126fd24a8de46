// EGL backend of GlContext (surfaceless, pbuffer-free): for machines with a GPU driver or Mesa's
// EGL. Selected with -DICUB_TWIN_GL_BACKEND=EGL; MuJoCo then loads GL through EGL.
#include <EGL/egl.h>
#include <GL/gl.h>

#include "common/error.hpp"
#include "sim/gl_context.hpp"

namespace icub::sim {

struct GlContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  impl_->display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (impl_->display == EGL_NO_DISPLAY || !eglInitialize(impl_->display, nullptr, nullptr)) {
    throw Error("eglInitialize failed: no EGL display");
  }
  const EGLint config_attributes[] = {EGL_RED_SIZE,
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
    throw Error("eglChooseConfig found no suitable configuration");
  }
  eglBindAPI(EGL_OPENGL_API);
  impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, nullptr);
  if (impl_->context == EGL_NO_CONTEXT) throw Error("eglCreateContext failed");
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
