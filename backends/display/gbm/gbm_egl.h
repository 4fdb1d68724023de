// EGL on a GBM device: the display from eglGetPlatformDisplayEXT with
// EGL_PLATFORM_GBM_KHR (EGL_KHR_platform_gbm, or Mesa's older
// EGL_MESA_platform_gbm of the same number), an OpenGL ES 2.0 config whose
// native visual is the gbm_surface's format (Mesa's GBM platform matches
// EGL_NATIVE_VISUAL_ID against the GBM fourcc), a window surface on the
// gbm_surface and a context. eglSwapBuffers ends a frame: the buffer object
// it finished is the surface's front buffer, for gbm_surface_lock_front_buffer.
#pragma once

#include <EGL/egl.h>
#include <gbm.h>

#include <cstdint>
#include <memory>
#include <string>

#include "runtime/core/error.h"

namespace facet::gbm {

class GbmEgl {
 public:
  // device_unavailable naming the EGL call that failed, or the extension the
  // EGL library lacks. `label` ("/dev/dri/card0") starts each message.
  static Result<std::unique_ptr<GbmEgl>> create(gbm_device* device, gbm_surface* surface, std::uint32_t format,
                                                const std::string& label);
  ~GbmEgl();
  GbmEgl(const GbmEgl&) = delete;
  GbmEgl& operator=(const GbmEgl&) = delete;

  EGLDisplay display() const { return display_; }
  EGLSurface surface() const { return surface_; }
  EGLContext context() const { return context_; }
  // device_unavailable naming eglSwapBuffers and its EGL error.
  Status swap();

 private:
  explicit GbmEgl(std::string label) : label_(std::move(label)) {}
  Status open_display(gbm_device* device);
  Status choose_config(std::uint32_t format);
  Status create_surface_and_context(gbm_surface* surface);
  Error egl_error(const char* call) const;

  std::string label_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLConfig config_ = nullptr;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace facet::gbm
