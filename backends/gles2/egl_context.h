// A headless OpenGL ES 2.0 context through EGL. Displays are tried in order:
// EGL_MESA_platform_surfaceless (no window system, X server or GPU needed), then
// EGL_DEFAULT_DISPLAY. The context is made current with no surface where the
// display has EGL_KHR_surfaceless_context, else with a 1x1 pbuffer: the backend
// draws into a framebuffer object either way. The display work extends
// EglSurfaceKind with GBM/DRM and X11 window surfaces.
#pragma once

#include <EGL/egl.h>

#include <cstdint>
#include <memory>

#include "backends/gles2/gl_context.h"

namespace facet::gles2 {

enum class EglSurfaceKind : std::uint8_t {
  automatic = 0,  // surfaceless where the display allows it, else a pbuffer
  surfaceless,    // EGL_KHR_surfaceless_context only
  pbuffer,        // a 1x1 pbuffer only
};

struct EglContextDesc {
  EglSurfaceKind surface = EglSurfaceKind::automatic;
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

  EGLDisplay display() const { return display_; }
  EglSurfaceKind surface_kind() const { return kind_; }

 private:
  explicit EglContext(const EglContextDesc& desc) : desc_(desc) {}
  Status open_display();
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
