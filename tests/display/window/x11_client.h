// The test's own connection to the X server the window is on, doing what a
// person and a window manager would: reading the window's pixels back
// (XGetImage, as a screenshot does), moving the pointer, pressing buttons and
// keys (XTest: real X input events, through the server to SDL), and asking
// the window to close (the WM_DELETE_WINDOW message a window manager sends
// for the close button, ICCCM 4.1.2.7).
//
// Xlib's headers stay in x11_client.cpp: they define macros (Status, None,
// Bool) that would break facet's names in the tests that include this.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "runtime/core/error.h"

struct SDL_Window;

namespace facet::window::testing {

// A window's pixels as the X server has them: 32 bits a pixel (a depth-24
// visual), rows of width x 4 bytes, the bytes B, G, R and a pad.
struct WindowPixels {
  std::int32_t width = 0, height = 0;
  std::vector<std::uint8_t> bgrx;
  const std::uint8_t* at(std::int32_t x, std::int32_t y) const {
    return bgrx.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
  }
};

class X11Client {
 public:
  // The X window of an SDL window, on a new connection to $DISPLAY.
  static Result<std::unique_ptr<X11Client>> open(SDL_Window* window);
  ~X11Client();
  X11Client(const X11Client&) = delete;
  X11Client& operator=(const X11Client&) = delete;

  Result<WindowPixels> read_pixels();
  // Window pixel (x, y) in root coordinates, then XTest's pointer there.
  void move_pointer(std::int32_t x, std::int32_t y);
  void button(bool down);
  void key(unsigned long keysym, bool down);
  void ask_to_close();
  void flush();

 private:
  X11Client(void* display, unsigned long window) : display_(display), window_(window) {}
  void* display_;         // Display*
  unsigned long window_;  // Window (an XID)
};

}  // namespace facet::window::testing
