// A headless OpenGL ES 2.0 context through Mesa's EGL, drawing into an offscreen
// framebuffer object: EGL_PLATFORM_SURFACELESS_MESA (eglGetPlatformDisplayEXT),
// else EGL_DEFAULT_DISPLAY, a GLES2 context made current with no surface
// (EGL_KHR_surfaceless_context), and an FBO of RGBA8 colour and 24-bit depth
// (GL_OES_depth24; 16-bit where the driver lacks it). Only the Mesa reference
// tool links EGL; facet's libraries never do.
#pragma once

#include <EGL/egl.h>
#include <GLES2/gl2.h>
#include <memory>
#include <string>

#include "runtime/core/error.h"
#include "runtime/render/image.h"

namespace facet::mesa_reference {

class EglContext {
 public:
  // device_unavailable, naming the EGL or GL call that failed, when there is no
  // driver, no GLES2 config or no complete framebuffer of that size.
  static Result<std::unique_ptr<EglContext>> create(std::int32_t width, std::int32_t height);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;
  // Whether GL_EXTENSIONS names `extension`.
  bool has_extension(const char* extension) const;

  // The framebuffer's pixels, top row first, as ABGR8888 (bytes R, G, B, A).
  Image read_pixels() const;

 private:
  EglContext() = default;
  Status init_display();
  Status init_context();
  Status init_framebuffer(std::int32_t width, std::int32_t height);

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
  std::int32_t width_ = 0, height_ = 0;
};

}  // namespace facet::mesa_reference
