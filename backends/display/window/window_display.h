// facet::window_display: the desktop simulator's display, a window on an X
// desktop through SDL2, behind the display interface (display.h), so that an
// app written for a board runs unchanged on a developer's machine and shows
// what the board's panel shows.
//
// Cpu targets, as the DRM display's: the software backend renders into a
// cached shadow (the logical image); present() copies it, turned by the
// panel's rotation (copy_rotated), into a streaming texture of the display's
// pixel format and mode size, which the renderer draws scaled by an integer
// factor (nearest neighbour: each pixel an N x N block) and presents. Band
// renderers write the locked texture directly (Target::cpu.output; SDL's
// locked pixels are write-only, as a dumb buffer is). Present modes: vsync
// presents with SDL_RENDERER_PRESENTVSYNC (the desktop's refresh, where the
// renderer has vsync); mailbox and immediate present without it. A frame
// is shown when present() returns: the flip is counted then, and acquire
// never waits.
//
// Input: the window's mouse and keys go into an InputQueue (window_input.h);
// its close button is the loop's quit: raise(SIGTERM), which the frame loop's
// signalfd reads as it reads a real SIGTERM (event_loop.h), or, without a
// loop blocking it, ends the program as SIGTERM does. event_fd() is the X
// connection's fd, so the loop sleeps in poll() until X has events for the
// window (no timer: an idle simulator uses no CPU). The window is not
// resizable; a window manager that resizes it anyway gets the image at the
// top-left corner, at its scale, on black.
//
// With WindowRenderer::gles2 the targets are egl ones instead: the window's
// OpenGL ES 2.0 context and EGL surface (window_gles2.h), which the GLES2
// backend draws into at the logical size; present() swaps. Scale 1 and no
// rotation there (the backend would have to turn and scale the image).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "backends/display/display.h"
#include "backends/display/window/window_gles2.h"
#include "backends/display/window/window_input.h"
#include "backends/display/window/window_sdl.h"

namespace facet::window {

enum class WindowRenderer : std::uint8_t {
  automatic = 0,  // SDL's first renderer that works here (OpenGL on a desktop), else its software one
  software,       // SDL's software renderer: the same bytes on every machine (the tests read them back)
  gles2,          // no SDL renderer: an OpenGL ES 2.0 context on the window, egl targets (window_gles2.h)
};

struct WindowDisplayDesc {
  // rotation, format (undefined: XRGB8888), present and mode (WxH: the
  // panel's mode size, unturned; preferred and current: width x height) are
  // taken; device, connector, buffers are not the window's.
  display::DisplayDesc display;
  std::int32_t width = 0, height = 0;  // the logical image where display.mode gives no size; 1..16384
  std::int32_t scale = 1;              // window pixels per panel pixel, 1..8
  WindowRenderer renderer = WindowRenderer::automatic;
  std::string title = "facet";
  input::InputQueue* input = nullptr;         // where the mouse and keys go; null: nowhere
  const input::ActionMap* actions = nullptr;  // the keys' actions (input.keys); null: none
  bool close_raises_sigterm = true;           // false: close_requested() only (tests, a loop of the app's own)
};

class WindowDisplay final : public display::Display {
 public:
  // invalid_argument for a bad desc (naming the field), unsupported for a
  // format SDL has no texture for or a video driver other than X11,
  // device_unavailable where no X display answers.
  static Result<std::unique_ptr<WindowDisplay>> create(const WindowDisplayDesc& desc);
  ~WindowDisplay() override;
  WindowDisplay(const WindowDisplay&) = delete;
  WindowDisplay& operator=(const WindowDisplay&) = delete;

  const display::DisplayInfo& info() const override { return info_; }
  Result<display::Target> acquire() override;
  Status present(const display::PresentDesc& desc = {}) override;
  bool target_ready() const override { return true; }
  display::FlipTiming timing() const override { return timing_; }
  int event_fd() const override { return x11_fd_; }
  Status dispatch_events() override;
  // Off: present() shows black, as a blanked panel would.
  Status set_power(bool on) override;
  bool powered() const override { return powered_; }

  // The window's close button was pressed (or SDL_QUIT came).
  bool close_requested() const { return close_requested_; }
  std::int32_t scale() const { return scale_; }
  SDL_Window* sdl_window() const { return window_.get(); }

 private:
  WindowDisplay(const WindowDisplayDesc& desc, display::DisplayInfo info);
  Status open_window(const WindowDisplayDesc& desc);
  Status open_renderer(WindowRenderer renderer, display::PresentMode present);
  Status open_texture();
  Status draw_texture();
  Result<display::Target> acquire_egl();
  Status present_egl();
  Status count_flip();
  void on_close();

  std::unique_ptr<SdlVideo> video_;
  SdlWindowPtr window_;
  SdlRendererPtr renderer_;
  SdlTexturePtr texture_;
  std::unique_ptr<SdlGlesContext> gles_;  // renderer gles2 only
  display::DisplayInfo info_;
  display::FlipTiming timing_;
  WindowInput input_;
  std::vector<std::uint32_t> shadow_;  // 32-bit words: aligned for every format
  std::int32_t shadow_stride_ = 0;
  std::int32_t scale_ = 1;
  int x11_fd_ = -1;
  std::uint64_t next_frame_ = 1;
  void* locked_ = nullptr;  // the texture's pixels between acquire and present
  std::int32_t locked_pitch_ = 0;
  bool egl_acquired_ = false;  // renderer gles2: between acquire and present
  bool close_raises_sigterm_ = true;
  bool close_requested_ = false;
  bool powered_ = true;
};

}  // namespace facet::window
