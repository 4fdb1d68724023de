// One fragment's way into the target, shared by the triangle, line and point
// rasterizers: 16.16 colour to 8-bit channels, the depth test and write (book
// 4.2.3's Z-buffer with GL's compare functions), the texel that modulates the
// colour, dither and encoding. Integer arithmetic only.
#pragma once

#include <algorithm>
#include <cstdint>

#include "backends/soft/depth_test.h"
#include "backends/soft/raster_target.h"
#include "backends/soft/raster_types.h"
#include "backends/soft/texture_sampler.h"
#include "runtime/render/pixel_codec.h"

namespace facet::soft {

// A 16.16 colour varying (0..255) as an 8-bit channel, rounded to nearest.
inline std::uint8_t to_channel(std::int64_t v) {
  const std::int64_t c = (v + (1 << (varying_frac_bits - 1))) >> varying_frac_bits;
  return std::uint8_t(std::clamp<std::int64_t>(c, 0, 255));
}

// Depth test and write for one pixel; true when the pixel is to be coloured.
// z is 0.32; a 16-bit buffer keeps its top 16 bits.
template <class Depth>
bool depth_pass(const RasterState& state, Depth* d, std::uint32_t z) {
  const auto stored_z = Depth(z >> (32 - 8 * sizeof(Depth)));
  if (!depth_compare(state.depth_compare, stored_z, *d)) return false;
  if (state.depth_write) *d = stored_z;
  return true;
}

// The texel at 16.16 texcoords (u, v) of the state's texture, at its level of detail.
inline Rgba8 texel_at(const RasterState& state, std::int64_t u, std::int64_t v) {
  return sample_texture(*state.texture, state.texture_lod, u, v);
}

// The colour of a fragment from its 16.16 varyings (raster_types.h's order):
// the flat colour or the interpolated one, times the texel at (u, v).
inline Rgba8 fragment_color(const RasterState& state, const std::int64_t varyings[max_varyings]) {
  const Rgba8 color = state.flat ? state.flat_color
                                 : Rgba8{to_channel(varyings[varying_r]), to_channel(varyings[varying_g]),
                                         to_channel(varyings[varying_b]), to_channel(varyings[varying_a])};
  if (!state.texture) return color;
  return modulate(color, texel_at(state, varyings[varying_u], varyings[varying_v]));
}

// Tests and writes one fragment at logical pixel (px, py), which must lie inside
// target.bounds; shade() gives its colour and is called only when the depth test
// passes. Returns whether the pixel was written. For primitives of a few pixels
// (lines, points); triangle spans walk their rows with their own pointers.
template <class Codec, class Depth, class Shade>
bool write_fragment(const RasterState& state, const RasterTarget& target, std::int32_t px, std::int32_t py,
                    std::uint32_t z, Shade&& shade) {
  const std::int64_t sx = px - target.origin_x, sy = py - target.origin_y;
  if (target.depth && state.depth_test) {
    Depth* d = reinterpret_cast<Depth*>(target.depth + sy * target.depth_stride) + sx;
    if (!depth_pass(state, d, z)) return false;
  }
  Rgba8 c = shade();
  if (target.dither) c = pixel_codec::dither_565(c, px, py);
  Codec::encode(c, target.color + sy * target.color_stride + sx * Codec::bytes);
  return true;
}

}  // namespace facet::soft
