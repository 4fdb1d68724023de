// The SDL2 pieces the window display holds, each released by its owner: the
// video subsystem (SdlVideo: SDL_InitSubSystem with the hints facet needs,
// SDL_QuitSubSystem at the end), the window, its renderer and the streaming
// texture. Also the two facts the display asks SDL for: the SDL pixel format
// of a facet format, and the fd of the X connection, which the frame loop
// polls (SDL has no fd of its own).
//
// Hints set before SDL starts video: SDL_HINT_NO_SIGNAL_HANDLERS, so that
// SIGINT and SIGTERM stay the loop's (its signalfd, event_loop.h) instead of
// becoming SDL_QUIT events; nearest-neighbour scaling for the textures; the
// click that focuses the window counted as a click (a touch).
#pragma once

#include <SDL2/SDL.h>

#include <memory>
#include <optional>

#include "runtime/backend/pixel_format.h"
#include "runtime/core/error.h"

namespace facet::window {

// SDL's video subsystem while it lives. device_unavailable where no display
// answers, the message naming DISPLAY and suggesting --display headless.
class SdlVideo {
 public:
  static Result<std::unique_ptr<SdlVideo>> start();
  ~SdlVideo();
  SdlVideo(const SdlVideo&) = delete;
  SdlVideo& operator=(const SdlVideo&) = delete;

 private:
  SdlVideo() = default;
};

struct SdlWindowDeleter {
  void operator()(SDL_Window* window) const { SDL_DestroyWindow(window); }
};
struct SdlRendererDeleter {
  void operator()(SDL_Renderer* renderer) const { SDL_DestroyRenderer(renderer); }
};
struct SdlTextureDeleter {
  void operator()(SDL_Texture* texture) const { SDL_DestroyTexture(texture); }
};
using SdlWindowPtr = std::unique_ptr<SDL_Window, SdlWindowDeleter>;
using SdlRendererPtr = std::unique_ptr<SDL_Renderer, SdlRendererDeleter>;
using SdlTexturePtr = std::unique_ptr<SDL_Texture, SdlTextureDeleter>;

// SDL's name for the same bytes: XRGB8888 is SDL_PIXELFORMAT_RGB888 (SDL2's
// 32-bit XRGB), RGB565 SDL_PIXELFORMAT_RGB565, and so on; nullopt for a format
// SDL has no texture format for (RGB565_BE).
std::optional<std::uint32_t> sdl_format_for(PixelFormat format);

// The fd of the window's X connection (SDL_GetWindowWMInfo, ConnectionNumber),
// readable when X has events for it. unsupported under another video driver
// (Wayland, KMSDRM), naming it and suggesting SDL_VIDEODRIVER=x11.
Result<int> x11_connection_fd(SDL_Window* window);

// "SDL_CreateWindow: <SDL_GetError()>".
Error sdl_error(ErrorCode code, const char* call);

}  // namespace facet::window
