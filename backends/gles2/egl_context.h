// A headless OpenGL ES 2.0 context through EGL. Displays are tried in order:
// EGL_MESA_platform_surfaceless (no window system, X server or GPU needed), then
// EGL_DEFAULT_DISPLAY. The context is made current with no surface where the
// display has EGL_KHR_surfaceless_context, else with a 1x1 pbuffer: the backend
// draws into a framebuffer object either way. With EglContextDesc::screen the
// pbuffer has the screen's size and depth, and stands in for a display's
// window surface: the backend draws its frames into its default framebuffer
// (gl_context.h), which tests read back with glReadPixels.
#pragma once

#include <EGL/egl.h>

#include <cstdint>
#include <memory>
#include <optional>

#include "backends/gles2/gl_context.h"

namespace facet::gles2 {

enum class EglSurfaceKind : std::uint8_t {
  automatic = 0,  // surfaceless where the display allows it, else a pbuffer
  surfaceless,    // EGL_KHR_surfaceless_context only
  pbuffer,        // a 1x1 pbuffer only
};

struct EglContextDesc {
  EglSurfaceKind surface = EglSurfaceKind::automatic;
  // A pbuffer screen (surface automatic or pbuffer): its logical size and turn.
  std::optional<ScreenSurface> screen;
  // The screen's colour buffer exactly 5-6-5 bits, as a 565 panel's (else 8-bit
  // channels); device_unavailable where the display has no such config.
  bool rgb565 = false;
};

class EglContext final : public GlContext {
 public:
  // device_unavailable, naming the EGL call that failed, where there is no EGL
  // display, no GL ES 2.0 config or no context.
  static Result<std::unique_ptr<EglContext>> create(const EglContextDesc& desc = {});
  ~EglContext() override;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  const char* name() const override;
  GlApi api() const override { return GlApi::gles2; }
  Status make_current() override;
  bool lost() const override { return lost_; }
  Status recreate() override;
  std::uint32_t generation() const override { return generation_; }
  const ScreenSurface* screen() const override { return desc_.screen ? &*desc_.screen : nullptr; }

  EGLDisplay display() const { return display_; }
  EGLSurface surface() const { return surface_; }  // the pbuffer, EGL_NO_SURFACE where there is none
  EGLContext egl_context() const { return context_; }
  EglSurfaceKind surface_kind() const { return kind_; }

 private:
  explicit EglContext(const EglContextDesc& desc) : desc_(desc) {}
  Status open_display();
  Status choose_config();
  Status create_context();
  void destroy_context();

  EglContextDesc desc_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLConfig config_ = nullptr;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;  // the pbuffer, where there is one
  EglSurfaceKind kind_ = EglSurfaceKind::surfaceless;
  bool lost_ = false;
  std::uint32_t generation_ = 0;
};

}  // namespace facet::gles2
