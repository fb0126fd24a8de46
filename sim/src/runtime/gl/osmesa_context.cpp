// OSMesa backend of GlContext. MuJoCo renders into its own off-screen framebuffer object, so the
// OSMesa colour buffer only has to exist; it is kept tiny.
#include <GL/osmesa.h>

#include <vector>

#include "common/error.hpp"
#include "sim/runtime/gl_context.hpp"

namespace icub::sim {

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(4 * 16 * 16);
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (impl_->context == nullptr) throw Error("OSMesaCreateContextExt failed: no off-screen GL");
  make_current();
}

GlContext::~GlContext() {
  if (impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void GlContext::make_current() {
  if (OSMesaGetCurrentContext() == impl_->context) return;  // already current: nothing to do
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    throw Error("OSMesaMakeCurrent failed");
  }
}

const char* GlContext::backend_name() {
  return "OSMesa";
}

std::string GlContext::renderer() const {
  const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return text != nullptr ? text : "unknown";
}

}  // namespace icub::sim
