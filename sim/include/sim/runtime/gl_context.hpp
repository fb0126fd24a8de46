// GlContext — an RAII off-screen OpenGL context for MuJoCo rendering, with no display.
//
// The backend is fixed at build time (CMake ICUB_TWIN_GL_BACKEND = OSMESA, the default, or EGL),
// because MuJoCo's GL loader picks EGL before OSMesa when both are in one process.
// Create the context before `mjr_makeContext`; it becomes current on the calling thread and must
// outlive every mjrContext made while it is current. Contexts are not shared between threads.
#pragma once

#include <memory>
#include <string>

namespace icub::sim {

class GlContext {
 public:
  // Creates a context and makes it current. Throws icub::Error if the GL backend is unavailable.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread (a no-op if it already is), e.g. before
  // rendering when several contexts live on one thread.
  void make_current();

  // "OSMesa" or "EGL", and the GL_RENDERER string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  static const char* backend_name();
  std::string renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icub::sim
