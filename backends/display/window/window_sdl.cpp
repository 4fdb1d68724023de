#include "backends/display/window/window_sdl.h"

#include <SDL2/SDL_syswm.h>

#include <cstdlib>
#include <string>

namespace facet::window {
namespace {

// No video driver named and no display to talk to: say which variable is
// missing rather than SDL's "No available video device".
bool no_display_named() {
  return !std::getenv("SDL_VIDEODRIVER") && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY");
}

std::string display_variable() {
  const char* display = std::getenv("DISPLAY");
  return display ? std::string("DISPLAY=") + display : std::string("DISPLAY is not set");
}

}  // namespace

Error sdl_error(ErrorCode code, const char* call) {
  return make_error(code, std::string("window display: ") + call + ": " + SDL_GetError());
}

Result<std::unique_ptr<SdlVideo>> SdlVideo::start() {
  if (no_display_named())
    return make_error(ErrorCode::device_unavailable,
                      "window display: no X display to open a window on: DISPLAY is not set (run under an X "
                      "server, Xvfb included, or draw with --display headless)");
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  SDL_SetHint(SDL_HINT_RENDER_SCALE_QUALITY, "nearest");
  // A touch screen has no focus: the click that focuses the window is a touch
  // too (SDL drops a click within 10 ms of the window's focus otherwise).
  SDL_SetHint(SDL_HINT_MOUSE_FOCUS_CLICKTHROUGH, "1");
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
    return make_error(ErrorCode::device_unavailable,
                      "window display: SDL_InitSubSystem(SDL_INIT_VIDEO): " + std::string(SDL_GetError()) + " (" +
                          display_variable() + "; without an X server, use --display headless)");
  return std::unique_ptr<SdlVideo>(new SdlVideo());
}

// The last of SDL's users also ends SDL itself: SDL_Quit closes what the
// subsystems leave open (its D-Bus connection for the input method and the
// screensaver), which SDL_QuitSubSystem does not.
SdlVideo::~SdlVideo() {
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
  if (SDL_WasInit(SDL_INIT_EVERYTHING) == 0) SDL_Quit();
}

std::optional<std::uint32_t> sdl_format_for(PixelFormat format) {
  switch (format) {
    case PixelFormat::xrgb8888: return SDL_PIXELFORMAT_RGB888;
    case PixelFormat::argb8888: return SDL_PIXELFORMAT_ARGB8888;
    case PixelFormat::abgr8888: return SDL_PIXELFORMAT_ABGR8888;
    case PixelFormat::rgb565: return SDL_PIXELFORMAT_RGB565;
    case PixelFormat::bgr565: return SDL_PIXELFORMAT_BGR565;
    case PixelFormat::rgb565_be:
    case PixelFormat::undefined: break;
  }
  return std::nullopt;
}

Result<int> x11_connection_fd(SDL_Window* window) {
  SDL_SysWMinfo info;
  SDL_VERSION(&info.version);
  if (!SDL_GetWindowWMInfo(window, &info)) return sdl_error(ErrorCode::unsupported, "SDL_GetWindowWMInfo");
  if (info.subsystem != SDL_SYSWM_X11)
    return make_error(ErrorCode::unsupported, std::string("window display: SDL's video driver ") +
                                                  SDL_GetCurrentVideoDriver() +
                                                  " gives no fd for the frame loop to poll; run with "
                                                  "SDL_VIDEODRIVER=x11 (XWayland on a Wayland desktop)");
  return ConnectionNumber(info.info.x11.display);
}

}  // namespace facet::window
