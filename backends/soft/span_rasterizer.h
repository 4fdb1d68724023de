// The per-pixel stage (book 4.2.4-4.2.5: scanline fill with a Z-buffer, 4.4.1
// Gouraud interpolation): walks a set-up triangle row by row, finds each row's
// span exactly from the edge functions, tests and writes depth, interpolates the
// varyings with perspective correction (via the per-vertex weights q = w_min/w),
// and encodes colour into the target. Integer arithmetic only.
#pragma once

#include <cstdint>

#include "backends/soft/texture_sampler.h"
#include "backends/soft/triangle_setup.h"
#include "runtime/render/backend.h"
#include "runtime/render/target.h"

namespace facet::soft {

// The target resolved for rasterization. Coordinates are logical pixels; surface
// pixel = logical - origin.
struct RasterTarget {
  std::uint8_t* color = nullptr;
  std::int32_t color_stride = 0;
  PixelFormat format = PixelFormat::xrgb8888;
  std::uint8_t* depth = nullptr;
  std::int32_t depth_stride = 0;
  DepthFormat depth_format = DepthFormat::d32;
  std::int32_t origin_x = 0, origin_y = 0;
  Rect bounds;  // viewport, scissor and surface intersected: the only pixels written
  bool dither = false;
};

struct RasterState {
  bool depth_test = true;
  bool depth_write = true;
  CompareFunc depth_compare = CompareFunc::less;
  bool flat = false;
  Rgba8 flat_color;
  const SoftTexture* texture = nullptr;  // modulates the colour when set
};

// Returns the number of pixels written.
std::uint64_t rasterize_triangle(const TriangleSetup& tri, const RasterState& state, const RasterTarget& target);

}  // namespace facet::soft
