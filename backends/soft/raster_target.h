// What every rasterizer (triangles, lines, points) is handed besides its
// primitive: the target resolved for this frame, and the per-draw state that
// decides how a fragment is tested and coloured.
#pragma once

#include <cstdint>

#include "backends/soft/color_pipeline.h"
#include "backends/soft/soft_texture.h"
#include "runtime/backend/backend.h"
#include "runtime/backend/target.h"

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
  // Scanline mode's polygon ids (book 4.2.4), one uint32 a pixel laid out as
  // the depth: which triangle's fragment is nearest. Null outside that mode.
  std::uint8_t* ids = nullptr;
  std::int32_t ids_stride = 0;
};

// What a triangle's fragments do (scanline mode, book 4.2.4: "first calculate
// what you can see, then calculate what you do see").
enum class VisibilityPass : std::uint8_t {
  draw = 0,  // test depth, colour and write as the state says
  resolve,   // depth test and write, and the triangle's id where it passes: no colour
  shade,     // colour only where the id buffer holds the triangle's id: no depth test
};

struct PixelLighting;  // pixel_lighting.h

struct RasterState {
  bool depth_test = true;
  bool depth_write = true;
  CompareFunc depth_compare = CompareFunc::less;
  bool flat = false;                     // every fragment takes the flat colour instead of the interpolated one
  LinearColor flat_linear;               // the flat colour, linear (color_pipeline.h)
  Rgba8 flat_color;                      // flat_linear encoded: the whole fragment when there is no texture
  const SoftTexture* texture = nullptr;  // modulates the colour when set
  std::int32_t texture_lod = 0;          // lambda, 8.8 (texture_lod.h); set per triangle, 0 for lines and points
  BlendMode blend = BlendMode::opaque;
  // The alpha test: a fragment is kept when its 8-bit alpha >= this. 0 keeps
  // every fragment, 256 none (soft_backend.cpp derives it from alpha_cutoff).
  std::uint16_t alpha_threshold = 0;
  // Per-pixel (Phong) lighting of a triangle draw (pixel_lighting.h); null for
  // every other draw, whose colour is per vertex or flat.
  const PixelLighting* lighting = nullptr;
  bool lighting_back = false;                  // per triangle: the face shows its back, lit with the normal reversed
  VisibilityPass pass = VisibilityPass::draw;  // resolve and shade: opaque draws that test and write depth
};

inline void set_flat_color(RasterState& s, const LinearColor& c) {
  s.flat_linear = c;
  s.flat_color = encode_srgb(c);
}

}  // namespace facet::soft
