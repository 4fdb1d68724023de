#include "backends/display/window/window_gles2.h"

#include "backends/display/window/window_sdl.h"

namespace facet::window {
namespace {

// EGL's eglGetCurrent* (EGL 1.4, section 3.7.4), by the types of egl.h
// without including it: EGLDisplay, EGLSurface and EGLContext are pointers.
using GetCurrentPointer = void* (*)();
using GetCurrentSurface = void* (*)(std::int32_t readdraw);
constexpr std::int32_t egl_draw = 0x3059;  // EGL_DRAW

}  // namespace

void SdlGlesContext::request_attributes() {
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 2);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
}

Result<std::unique_ptr<SdlGlesContext>> SdlGlesContext::create(SDL_Window* window, display::PresentMode present) {
  SDL_GLContext context = SDL_GL_CreateContext(window);
  if (!context) return sdl_error(ErrorCode::device_unavailable, "SDL_GL_CreateContext(OpenGL ES 2.0)");
  std::unique_ptr<SdlGlesContext> gles(new SdlGlesContext(window, context));
  // A swap interval the driver refuses leaves its default: not an error.
  (void)SDL_GL_SetSwapInterval(present == display::PresentMode::vsync ? 1 : 0);
  return gles;
}

SdlGlesContext::~SdlGlesContext() { SDL_GL_DeleteContext(context_); }

Result<display::EglTarget> SdlGlesContext::make_current(std::int32_t width, std::int32_t height) {
  if (SDL_GL_MakeCurrent(window_, context_) != 0) return sdl_error(ErrorCode::device_lost, "SDL_GL_MakeCurrent");
  auto current_display = reinterpret_cast<GetCurrentPointer>(SDL_GL_GetProcAddress("eglGetCurrentDisplay"));
  auto current_surface = reinterpret_cast<GetCurrentSurface>(SDL_GL_GetProcAddress("eglGetCurrentSurface"));
  auto current_context = reinterpret_cast<GetCurrentPointer>(SDL_GL_GetProcAddress("eglGetCurrentContext"));
  if (!current_display || !current_surface || !current_context)
    return make_error(ErrorCode::device_unavailable,
                      "window display: SDL's GL library has no eglGetCurrent* (not EGL: is "
                      "SDL_VIDEO_X11_FORCE_EGL overridden?)");
  display::EglTarget target{current_display(), current_surface(egl_draw), current_context(), width, height};
  if (!target.egl_display || !target.egl_surface || !target.egl_context)
    return make_error(ErrorCode::device_unavailable, "window display: no current EGL display, surface or context");
  return target;
}

}  // namespace facet::window
