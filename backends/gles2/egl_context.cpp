#include "backends/gles2/egl_context.h"

#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>

#include "backends/gles2/egl_error.h"
#include "backends/gles2/gl_caps.h"
#include "backends/gles2/screen_turn.h"

namespace facet::gles2 {
namespace {

// The surfaceless platform needs no window system; older Mesa and other
// vendors' EGL offer only the default display.
EGLDisplay surfaceless_or_default_display() {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (names_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
    const auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display) {
      const EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (display != EGL_NO_DISPLAY) return display;
    }
  }
  return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

// eglInitialize on a display is not counted: the first eglTerminate ends every
// context on it. Contexts count their display's users, and the last one
// terminates it, so that two backends may live side by side.
std::mutex display_users_mutex;
int display_users = 0;

void add_display_user() {
  const std::lock_guard<std::mutex> lock(display_users_mutex);
  ++display_users;
}
bool remove_display_user() {
  const std::lock_guard<std::mutex> lock(display_users_mutex);
  return --display_users == 0;
}

}  // namespace

Result<std::unique_ptr<GlContext>> create_headless_context() {
  Result<std::unique_ptr<EglContext>> context = EglContext::create();
  if (!context) return context.error();
  return std::unique_ptr<GlContext>(std::move(*context));
}

Result<std::unique_ptr<EglContext>> EglContext::create(const EglContextDesc& desc) {
  std::unique_ptr<EglContext> context(new EglContext(desc));
  if (Status s = context->open_display(); !s) return s.error();
  if (Status s = context->create_context(); !s) return s.error();
  context->generation_ = 1;
  return context;
}

const char* EglContext::name() const {
  if (desc_.screen) return "EGL pbuffer screen";
  return kind_ == EglSurfaceKind::pbuffer ? "EGL pbuffer" : "EGL surfaceless";
}

Status EglContext::open_display() {
  display_ = surfaceless_or_default_display();
  if (display_ == EGL_NO_DISPLAY) return egl_error("eglGetPlatformDisplayEXT/eglGetDisplay");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) {
    display_ = EGL_NO_DISPLAY;  // nothing to terminate
    return egl_error("eglInitialize");
  }
  add_display_user();
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return egl_error("eglBindAPI(EGL_OPENGL_ES_API)");
  const bool surfaceless = names_extension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context");
  switch (desc_.surface) {
    case EglSurfaceKind::automatic:
      kind_ = surfaceless && !desc_.screen ? EglSurfaceKind::surfaceless : EglSurfaceKind::pbuffer;
      break;
    case EglSurfaceKind::surfaceless:
      if (desc_.screen)
        return make_error(ErrorCode::invalid_argument, "EGL: a screen needs a pbuffer, not a surfaceless context");
      if (!surfaceless)
        return make_error(ErrorCode::device_unavailable, "EGL: the display lacks EGL_KHR_surfaceless_context");
      kind_ = EglSurfaceKind::surfaceless;
      break;
    case EglSurfaceKind::pbuffer: kind_ = EglSurfaceKind::pbuffer; break;
  }
  return choose_config();
}

// The first OpenGL ES 2.0 config of the surface kind; for a screen, with depth
// and exactly 8-8-8 or 5-6-5 colour bits (eglChooseConfig sorts deeper colour first,
// EGL 1.5 3.4.1.2, so it is picked from the list).
Status EglContext::choose_config() {
  const EGLint surface_type = kind_ == EglSurfaceKind::pbuffer ? EGL_PBUFFER_BIT : 0;
  const EGLint depth = desc_.screen ? 16 : 0;
  const EGLint attributes[] = {
      EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT, EGL_SURFACE_TYPE, surface_type, EGL_DEPTH_SIZE, depth, EGL_NONE};
  EGLConfig configs[64];
  EGLint count = 0;
  if (!eglChooseConfig(display_, attributes, configs, 64, &count)) return egl_error("eglChooseConfig");
  for (EGLint i = 0; i < count; ++i) {
    EGLint red = 0, green = 0, blue = 0;
    eglGetConfigAttrib(display_, configs[i], EGL_RED_SIZE, &red);
    eglGetConfigAttrib(display_, configs[i], EGL_GREEN_SIZE, &green);
    eglGetConfigAttrib(display_, configs[i], EGL_BLUE_SIZE, &blue);
    const bool wanted = desc_.rgb565 ? red == 5 && green == 6 && blue == 5 : red == 8 && green == 8 && blue == 8;
    if (desc_.screen && !wanted) continue;
    config_ = configs[i];
    return {};
  }
  return make_error(ErrorCode::device_unavailable, std::string("EGL: eglChooseConfig found no OpenGL ES 2.0 config") +
                                                       (surface_type ? " with pbuffers" : "") +
                                                       (desc_.screen ? (desc_.rgb565 ? ", RGB565" : ", RGB888") : "") +
                                                       (depth ? " and a depth buffer" : ""));
}

Status EglContext::create_context() {
  const EGLint attributes[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
  context_ = eglCreateContext(display_, config_, EGL_NO_CONTEXT, attributes);
  if (context_ == EGL_NO_CONTEXT) return egl_error("eglCreateContext(OpenGL ES 2.0)");
  if (kind_ == EglSurfaceKind::pbuffer) {
    const ScreenSurface one{1, 1, Rotation::none};
    const ScreenSurface& s = desc_.screen ? *desc_.screen : one;
    const EGLint width = screen_width(s.rotation, s.width, s.height);
    const EGLint height = screen_height(s.rotation, s.width, s.height);
    const EGLint size[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    surface_ = eglCreatePbufferSurface(display_, config_, size);
    if (surface_ == EGL_NO_SURFACE)
      return egl_error(
          ("eglCreatePbufferSurface(" + std::to_string(width) + "x" + std::to_string(height) + ")").c_str());
  }
  lost_ = false;
  return make_current();
}

Status EglContext::make_current() {
  if (eglMakeCurrent(display_, surface_, surface_, context_)) return {};
  const EGLint code = eglGetError();
  if (code == EGL_CONTEXT_LOST) lost_ = true;
  return egl_error("eglMakeCurrent", code);
}

Status EglContext::recreate() {
  destroy_context();
  if (Status s = create_context(); !s) return s;
  ++generation_;
  return {};
}

void EglContext::destroy_context() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  surface_ = EGL_NO_SURFACE;
  context_ = EGL_NO_CONTEXT;
}

EglContext::~EglContext() {
  if (display_ == EGL_NO_DISPLAY) return;
  destroy_context();
  if (remove_display_user()) eglTerminate(display_);
}

}  // namespace facet::gles2
