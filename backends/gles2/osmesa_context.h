// OsMesaContext: a GlContext on Mesa's OSMesa, the off-screen desktop-GL driver
// (libOSMesa: llvmpipe, or softpipe with GALLIUM_DRIVER=softpipe). It needs no
// display, no window system and no EGL vendor, so the GLES2 backend runs on it
// where EGL cannot start: containers without /dev/dri, CI machines.
//
// The context is desktop GL (compatibility profile, 2.1 or later, with
// GL_ARB_ES2_compatibility): api() is GlApi::desktop_gl, and the backend's
// GLSL ES 1.00 shaders compile as written (Mesa takes "#version 100" there). It
// is made current on a 1x1 RGBA buffer of its own that nothing draws into: the
// backend renders into its own framebuffer object, of the target's size.
//
// Why a library of its own (facet::gles2_osmesa, not facet::gles2): the backend
// calls gl* functions directly, and libOSMesa exports every one of them under the
// same names as libGLESv2 does. A binary linking both would bind each gl* call to
// whichever library the loader finds first, so a backend on an EGL context could
// call into OSMesa's GL (or the reverse) with no context current there. Built
// from the same sources, facet::gles2_osmesa links libOSMesa instead of
// libEGL + libGLESv2; a program links one of the two libraries, never both.
#pragma once

#include <cstdint>
#include <memory>

#include "backends/gles2/gl_context.h"

// <GL/osmesa.h>'s context type, declared here so that including this header
// does not pull in <GL/gl.h>, which clashes with <GLES2/gl2.h>.
struct osmesa_context;

namespace facet::gles2 {

class OsMesaContext : public GlContext {
 public:
  // A context made current on the calling thread. device_unavailable, naming the
  // OSMesa call, where libOSMesa gives no GL 2.1 compatibility context or the one
  // it gives lacks GL_ARB_ES2_compatibility.
  static Result<std::unique_ptr<OsMesaContext>> create();
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  const char* name() const override { return "OSMesa"; }
  GlApi api() const override { return GlApi::desktop_gl; }
  Status make_current() override;
  // A software context is never lost by the driver; it is "lost" only after a
  // recreate() that failed left no context, so that the backend tries again.
  bool lost() const override { return context_ == nullptr; }
  Status recreate() override;
  std::uint32_t generation() const override { return generation_; }

 private:
  OsMesaContext() = default;
  // Creates the context and makes it current; counts the creation.
  Status open();
  void close();

  osmesa_context* context_ = nullptr;
  // The 1x1 RGBA colour buffer OSMesaMakeCurrent needs; nothing is drawn to it.
  std::uint32_t pixel_ = 0;
  std::uint32_t generation_ = 0;
};

}  // namespace facet::gles2
