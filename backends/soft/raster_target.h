// What every rasterizer (triangles, lines, points) is handed besides its
// primitive: the target resolved for this frame, and the per-draw state that
// decides how a fragment is tested and coloured.
#pragma once

#include <cstdint>

#include "backends/soft/soft_texture.h"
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
  bool flat = false;  // every fragment takes flat_color instead of the interpolated colour
  Rgba8 flat_color;
  const SoftTexture* texture = nullptr;  // modulates the colour when set
  std::int32_t texture_lod = 0;          // lambda, 8.8 (texture_lod.h); set per triangle, 0 for lines and points
  BlendMode blend = BlendMode::opaque;
  // The alpha test: a fragment is kept when its 8-bit alpha >= this. 0 keeps
  // every fragment, 256 none (soft_backend.cpp derives it from alpha_cutoff).
  std::uint16_t alpha_threshold = 0;
};

}  // namespace facet::soft
