#include "backends/display/gbm/gbm_egl.h"

#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace facet::gbm {
namespace {

// Whether the space-separated list names `name` exactly.
bool lists(const char* extensions, const char* name) {
  if (!extensions) return false;
  const std::size_t length = std::strlen(name);
  for (const char* at = std::strstr(extensions, name); at; at = std::strstr(at + 1, name))
    if ((at == extensions || at[-1] == ' ') && (at[length] == ' ' || at[length] == '\0')) return true;
  return false;
}

}  // namespace

Error GbmEgl::egl_error(const char* call) const {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  return make_error(ErrorCode::device_unavailable, label_ + ": " + call + " failed (EGL error " + code + ")");
}

Result<std::unique_ptr<GbmEgl>> GbmEgl::create(gbm_device* device, gbm_surface* surface, std::uint32_t format,
                                               const std::string& label) {
  std::unique_ptr<GbmEgl> egl(new GbmEgl(label));
  if (Status s = egl->open_display(device); !s) return s.error();
  if (Status s = egl->choose_config(format); !s) return s.error();
  if (Status s = egl->create_surface_and_context(surface); !s) return s.error();
  return egl;
}

Status GbmEgl::open_display(gbm_device* device) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!lists(client, "EGL_KHR_platform_gbm") && !lists(client, "EGL_MESA_platform_gbm"))
    return make_error(ErrorCode::device_unavailable,
                      label_ + ": the EGL library has neither EGL_KHR_platform_gbm nor EGL_MESA_platform_gbm");
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display)
    return make_error(ErrorCode::device_unavailable, label_ + ": EGL has no eglGetPlatformDisplayEXT");
  display_ = get_platform_display(EGL_PLATFORM_GBM_KHR, device, nullptr);
  if (display_ == EGL_NO_DISPLAY) return egl_error("eglGetPlatformDisplayEXT(EGL_PLATFORM_GBM_KHR)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) {
    display_ = EGL_NO_DISPLAY;
    return egl_error("eglInitialize");
  }
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return egl_error("eglBindAPI(EGL_OPENGL_ES_API)");
  return {};
}

Status GbmEgl::choose_config(std::uint32_t format) {
  const EGLint attributes[] = {
      EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT, EGL_DEPTH_SIZE, 16, EGL_NONE};
  EGLint count = 0;
  if (!eglChooseConfig(display_, attributes, nullptr, 0, &count)) return egl_error("eglChooseConfig");
  std::vector<EGLConfig> configs(static_cast<std::size_t>(count));
  if (count > 0 && !eglChooseConfig(display_, attributes, configs.data(), count, &count))
    return egl_error("eglChooseConfig");
  for (const EGLConfig config : configs) {
    EGLint visual = 0;
    if (eglGetConfigAttrib(display_, config, EGL_NATIVE_VISUAL_ID, &visual) && std::uint32_t(visual) == format) {
      config_ = config;
      return {};
    }
  }
  return make_error(ErrorCode::device_unavailable, label_ +
                                                       ": no OpenGL ES 2.0 window config with depth has the "
                                                       "scan-out format as its native visual (" +
                                                       std::to_string(count) + " configs)");
}

Status GbmEgl::create_surface_and_context(gbm_surface* surface) {
  surface_ = eglCreateWindowSurface(display_, config_, reinterpret_cast<EGLNativeWindowType>(surface), nullptr);
  if (surface_ == EGL_NO_SURFACE) return egl_error("eglCreateWindowSurface(gbm_surface)");
  const EGLint attributes[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
  context_ = eglCreateContext(display_, config_, EGL_NO_CONTEXT, attributes);
  if (context_ == EGL_NO_CONTEXT) return egl_error("eglCreateContext(OpenGL ES 2.0)");
  if (!eglMakeCurrent(display_, surface_, surface_, context_)) return egl_error("eglMakeCurrent");
  return {};
}

Status GbmEgl::swap() {
  if (!eglSwapBuffers(display_, surface_)) return egl_error("eglSwapBuffers");
  return {};
}

GbmEgl::~GbmEgl() {
  if (display_ == EGL_NO_DISPLAY) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  eglTerminate(display_);
}

}  // namespace facet::gbm
