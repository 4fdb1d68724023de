// The records that travel through the software pipeline (book 4.1's stages):
//   ClipVertex   per vertex, facet::real: clip-space position and varyings
//   ScreenVertex per vertex after snapping: all integer from here on
// and the integer formats they use. docs/RASTERIZER.md lists the same table.
#pragma once

#include <cstdint>

#include "runtime/math/real.h"

namespace facet::soft {

// Varyings interpolated per pixel: linear rgba colour, then texture uv, then, for
// per-pixel (Phong) lighting only, the unit view-space normal and the view-space
// position (pixel_lighting.h); other draws leave those unused.
constexpr int varying_r = 0, varying_g = 1, varying_b = 2, varying_a = 3, varying_u = 4, varying_v = 5;
constexpr int varying_nx = 6, varying_ny = 7, varying_nz = 8, varying_px = 9, varying_py = 10, varying_pz = 11;
constexpr int max_varyings = 12;
// Lines and points are lit per vertex: they read the colour and texcoords only.
constexpr int vertex_lit_varyings = varying_nx;

struct ClipVertex {
  rvec4 position;               // clip space, OpenGL conventions
  real varyings[max_varyings];  // colour in [0, 1], uv in texture units
};

// Sub-pixel precision of snapped coordinates: 28.4 fixed point, so a vertex lands
// on a 1/16-pixel grid. Pixel centres are at half-integers: pixel (px, py) is
// sampled at (16 px + 8, 16 py + 8).
constexpr int subpixel_bits = 4;
constexpr std::int32_t subpixel_one = 1 << subpixel_bits;

// The first pixel whose centre (16 p + 8) is at or after sub-pixel lo, and the
// last whose centre is at or before hi: ceil((lo - 8) / 16) and
// floor((hi - 8) / 16) as arithmetic shifts (>> floors negative values too).
constexpr std::int32_t first_pixel_at_or_after(std::int32_t lo) {
  return (lo - subpixel_one / 2 + subpixel_one - 1) >> subpixel_bits;
}
constexpr std::int32_t last_pixel_at_or_before(std::int32_t hi) { return (hi - subpixel_one / 2) >> subpixel_bits; }

// Snapped coordinates stay within +-2^18 sub-pixels (16384 pixels): clipping
// against the guard band guarantees it, and it keeps edge functions within 2^38.
constexpr std::int32_t max_screen_pixels = 1 << 14;

// Varyings after snapping: signed 16.16 fixed point (colour scaled to 0..255).
constexpr int varying_frac_bits = 16;

// A depth stepped across a triangle stays within this many units of the range
// of its vertices' depths (span_interpolation.h derives the bound).
constexpr std::uint32_t depth_stray = 1u << 14;

// Which of a snapped vertex's values the span shaders may leave unclamped
// (span_shaders.h's in_range()), worked out once per vertex when it is snapped.
enum UnclampedBits : std::uint32_t {
  unclamped_depth = 1,  // z at least depth_stray from either end of the depth range
  unclamped_rgb = 2,    // varying_r .. varying_b inside [0, 1] once rounded to linear 8.4
};

struct ScreenVertex {
  std::int32_t x = 0, y = 0;  // 28.4, logical image coordinates, row 0 at the top
  std::uint32_t z = 0;        // depth, unsigned 0.32: 0 = near plane, 2^32-1 = far plane
  std::int32_t varyings[max_varyings] = {};
  // UnclampedBits of z and the colour, set by snap.h's functions (or
  // mark_unclamped after writing the values by hand); 0 takes the clamping path.
  std::uint32_t unclamped = 0;
};

// Perspective weights: q_i = w_min / w_i of a triangle's vertices, unsigned 0.16
// (the largest is exactly 1.0 = 2^16). Normalising by the triangle's nearest
// vertex keeps 1/w inside a fixed range whatever the scene's scale (Q16.16 could
// not hold 1/w for both w = 0.01 and w = 1000).
constexpr int perspective_bits = 16;

}  // namespace facet::soft
