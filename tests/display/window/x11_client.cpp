#include "tests/display/window/x11_client.h"

#include <SDL2/SDL.h>
#include <SDL2/SDL_syswm.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>

#include <cstring>
#include <string>

namespace facet::window::testing {
namespace {

::Display* xdisplay(void* display) { return static_cast<::Display*>(display); }

}  // namespace

Result<std::unique_ptr<X11Client>> X11Client::open(SDL_Window* window) {
  SDL_SysWMinfo info;
  SDL_VERSION(&info.version);
  if (!SDL_GetWindowWMInfo(window, &info) || info.subsystem != SDL_SYSWM_X11)
    return make_error(ErrorCode::unsupported, "the SDL window is not an X11 window");
  ::Display* display = XOpenDisplay(nullptr);
  if (!display) return make_error(ErrorCode::device_unavailable, "XOpenDisplay($DISPLAY) failed");
  int event_base = 0, error_base = 0, major = 0, minor = 0;
  if (!XTestQueryExtension(display, &event_base, &error_base, &major, &minor)) {
    XCloseDisplay(display);
    return make_error(ErrorCode::unsupported, "the X server has no XTEST extension");
  }
  return std::unique_ptr<X11Client>(new X11Client(display, info.info.x11.window));
}

X11Client::~X11Client() { XCloseDisplay(xdisplay(display_)); }

Result<WindowPixels> X11Client::read_pixels() {
  XWindowAttributes attributes;
  if (!XGetWindowAttributes(xdisplay(display_), window_, &attributes))
    return make_error(ErrorCode::device_unavailable, "XGetWindowAttributes failed");
  XImage* image = XGetImage(xdisplay(display_), window_, 0, 0, unsigned(attributes.width), unsigned(attributes.height),
                            AllPlanes, ZPixmap);
  if (!image) return make_error(ErrorCode::device_unavailable, "XGetImage failed");
  if (image->bits_per_pixel != 32 || image->byte_order != LSBFirst) {
    const int bits = image->bits_per_pixel;
    XDestroyImage(image);
    return make_error(ErrorCode::unsupported, "XGetImage gave " + std::to_string(bits) + " bits a pixel, not 32 LSB");
  }
  WindowPixels pixels;
  pixels.width = attributes.width;
  pixels.height = attributes.height;
  pixels.bgrx.resize(std::size_t(pixels.width) * std::size_t(pixels.height) * 4);
  for (std::int32_t y = 0; y < pixels.height; ++y)
    std::memcpy(pixels.bgrx.data() + std::size_t(y) * std::size_t(pixels.width) * 4,
                image->data + std::size_t(y) * std::size_t(image->bytes_per_line), std::size_t(pixels.width) * 4);
  XDestroyImage(image);
  return pixels;
}

void X11Client::move_pointer(std::int32_t x, std::int32_t y) {
  int root_x = 0, root_y = 0;
  ::Window child = 0;
  XTranslateCoordinates(xdisplay(display_), window_, DefaultRootWindow(xdisplay(display_)), x, y, &root_x, &root_y,
                        &child);
  XTestFakeMotionEvent(xdisplay(display_), DefaultScreen(xdisplay(display_)), root_x, root_y, CurrentTime);
}

void X11Client::button(bool down) {
  XTestFakeButtonEvent(xdisplay(display_), Button1, down ? True : False, CurrentTime);
}

void X11Client::key(unsigned long keysym, bool down) {
  XTestFakeKeyEvent(xdisplay(display_), XKeysymToKeycode(xdisplay(display_), keysym), down ? True : False, CurrentTime);
}

void X11Client::ask_to_close() {
  XEvent event{};
  event.xclient.type = ClientMessage;
  event.xclient.window = window_;
  event.xclient.message_type = XInternAtom(xdisplay(display_), "WM_PROTOCOLS", False);
  event.xclient.format = 32;
  event.xclient.data.l[0] = long(XInternAtom(xdisplay(display_), "WM_DELETE_WINDOW", False));
  event.xclient.data.l[1] = CurrentTime;
  XSendEvent(xdisplay(display_), window_, False, NoEventMask, &event);
}

void X11Client::flush() { XSync(xdisplay(display_), False); }

}  // namespace facet::window::testing
