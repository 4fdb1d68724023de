// The desktop window's OpenGL ES 2.0 context, for the GLES2 backend's
// on-screen path: SDL creates it on the window through EGL (SDL2 on X11 uses
// GLX unless SDL_HINT_VIDEO_X11_FORCE_EGL is set, which WindowDisplay sets
// before it makes the window), and the EGL display, surface and context are
// read back from EGL itself (eglGetCurrentDisplay, eglGetCurrentSurface,
// eglGetCurrentContext, through SDL_GL_GetProcAddress: SDL has loaded libEGL,
// facet links none) for display.h's EglTarget. A frame is shown by
// SDL_GL_SwapWindow; vsync is a swap interval of 1, the other present modes 0.
#pragma once

#include <SDL2/SDL.h>

#include <memory>

#include "backends/display/display.h"
#include "runtime/core/error.h"

namespace facet::window {

class SdlGlesContext {
 public:
  // Asks SDL for OpenGL ES 2.0 before the window is made (SDL_GL_SetAttribute).
  static void request_attributes();
  // device_unavailable naming the SDL or EGL call that failed.
  static Result<std::unique_ptr<SdlGlesContext>> create(SDL_Window* window, display::PresentMode present);
  ~SdlGlesContext();
  SdlGlesContext(const SdlGlesContext&) = delete;
  SdlGlesContext& operator=(const SdlGlesContext&) = delete;

  // The handles, the context made current on this thread.
  Result<display::EglTarget> make_current(std::int32_t width, std::int32_t height);
  void swap() { SDL_GL_SwapWindow(window_); }

 private:
  SdlGlesContext(SDL_Window* window, SDL_GLContext context) : window_(window), context_(context) {}
  SDL_Window* window_;
  SDL_GLContext context_;
};

}  // namespace facet::window
