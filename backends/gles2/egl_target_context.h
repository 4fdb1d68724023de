// The GL context of a display's EGL target (display.h's EglTarget: an EGL
// display, window surface and context that the display made and owns, as the
// GBM display does): the GLES2 backend draws its frames into that surface's
// default framebuffer (gl_context.h's screen), and the display's present()
// swaps it. The handles are the display's; this object only makes them
// current. A lost context cannot be made again here (the display owns it):
// recreate() says so, and the display is to be opened again.
#pragma once

#include <EGL/egl.h>

#include <cstdint>

#include "backends/gles2/gl_context.h"

namespace facet::gles2 {

struct EglTargetContextDesc {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLSurface surface = EGL_NO_SURFACE;
  EGLContext context = EGL_NO_CONTEXT;
  ScreenSurface screen;  // the logical size and the panel's turn (DisplayInfo's)
};

class EglTargetContext final : public GlContext {
 public:
  // The handles as given; make_current() says whether they work.
  explicit EglTargetContext(const EglTargetContextDesc& desc) : desc_(desc) {}

  const char* name() const override { return "EGL window surface"; }
  GlApi api() const override { return GlApi::gles2; }
  Status make_current() override;
  bool lost() const override { return lost_; }
  Status recreate() override;
  std::uint32_t generation() const override { return 1; }
  const ScreenSurface* screen() const override { return &desc_.screen; }

 private:
  EglTargetContextDesc desc_;
  bool lost_ = false;
};

}  // namespace facet::gles2
