// Where a frame is drawn: a colour surface (pointer, stride, size, format) that the
// caller owns, so the software backend renders straight into a DRM dumb buffer, an
// fbdev mapping, a band buffer or a rectangle of an application's UI buffer, with
// no copy. Optional depth surface; a viewport and a scissor inside the surface.
#pragma once

#include <algorithm>
#include <cstdint>

#include "runtime/backend/pixel_format.h"

namespace facet {

struct Rect {
  std::int32_t x = 0, y = 0;           // top-left, in surface pixels (row 0 at the top)
  std::int32_t width = 0, height = 0;  // 0 x 0 means "the whole surface"
  bool empty() const { return width <= 0 || height <= 0; }
  friend bool operator==(const Rect&, const Rect&) = default;
};

// The pixels in both a and b (empty, 0 x 0 at some corner, where none are).
inline Rect intersect(const Rect& a, const Rect& b) {
  const std::int32_t x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const std::int32_t x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

struct ColorSurface {
  void* pixels = nullptr;
  std::int32_t stride_bytes = 0;  // 0: width * bytes_per_pixel
  std::int32_t width = 0, height = 0;
  PixelFormat format = PixelFormat::xrgb8888;
};

enum class DepthFormat : std::uint8_t {
  d32 = 0,  // unsigned 0.32 fixed point, 0 = near, 0xFFFFFFFF = far
  d16 = 1,  // unsigned 0.16 fixed point
};

struct DepthSurface {
  void* pixels = nullptr;  // nullptr: the backend uses a buffer of its own
  std::int32_t stride_bytes = 0;
  DepthFormat format = DepthFormat::d32;
};

struct RenderTarget {
  ColorSurface color;
  DepthSurface depth;
  // Viewport and scissor are in logical image coordinates. Logical pixel (x, y) is
  // surface pixel (x - origin_x, y - origin_y); a band or tile of a larger image
  // sets the origin, so geometry and dither stay keyed to the logical image.
  Rect viewport;  // NDC (-1,-1) maps to the viewport's bottom-left corner; empty = the surface
  Rect scissor;   // pixels outside are never written; empty = no scissor
  std::int32_t origin_x = 0, origin_y = 0;
  bool dither = false;  // ordered dither for 565 formats
};

}  // namespace facet
