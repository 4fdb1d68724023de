// One fragment's way into the target, shared by the triangle, line and point
// rasterizers: the depth test and write (book 4.2.3's Z-buffer with GL's compare
// functions), the linear 16.16 colour times the decoded texel, encoded to sRGB
// (color_pipeline.h), the alpha test and blending on stored values (blend.h),
// dither and the pixel format's encoding. Integer arithmetic only.
#pragma once

#include <algorithm>
#include <cstdint>

#include "backends/soft/blend.h"
#include "backends/soft/depth_test.h"
#include "backends/soft/raster_target.h"
#include "backends/soft/raster_types.h"
#include "backends/soft/texture_sampler.h"
#include "runtime/backend/pixel_codec.h"

namespace facet::soft {

// A 16.16 alpha varying (0..255) as an 8-bit channel, rounded to nearest.
inline std::uint8_t to_channel(std::int64_t v) {
  const std::int64_t c = (v + (1 << (varying_frac_bits - 1))) >> varying_frac_bits;
  if (std::uint64_t(c) > 255u) [[unlikely]]
    return c < 0 ? 0 : 255;  // as linear_from_varying: a compare for the in-range value
  return std::uint8_t(c);
}

// A 0.32 depth as the buffer keeps it: a 16-bit buffer keeps its top 16 bits.
template <class Depth>
Depth stored_depth(std::uint32_t z) {
  return Depth(z >> (32 - 8 * sizeof(Depth)));
}

// Depth test and write for one pixel; true when the pixel is to be coloured.
template <class Depth>
bool depth_pass(const RasterState& state, Depth* d, std::uint32_t z) {
  const Depth stored_z = stored_depth<Depth>(z);
  if (!depth_compare(state.depth_compare, stored_z, *d)) return false;
  if (state.depth_write) *d = stored_z;
  return true;
}

// The texel at 16.16 texcoords (u, v) of the state's texture, at its level of detail.
inline Rgba8 texel_at(const RasterState& state, std::int64_t u, std::int64_t v) {
  return sample_texture(*state.texture, state.texture_lod, u, v);
}

// Linear colour from 16.16 colour varyings (0..255, linear).
inline LinearColor linear_color(std::int64_t r, std::int64_t g, std::int64_t b, std::int64_t a) {
  return {linear_from_varying(r), linear_from_varying(g), linear_from_varying(b), to_channel(a)};
}

// The stored colour of a fragment of linear colour c with texcoords (u, v): c
// times the texel, filtered on its stored values and decoded after filtering
// (the texture's decode table: sRGB or linear), encoded to sRGB; alpha times
// the texel's alpha, which is linear.
inline Rgba8 textured_color(const RasterState& state, const LinearColor& c, Rgba8 t) {
  const std::uint32_t* decode = state.texture->decode;
  return {encode_srgb(modulate_linear(c.r, decode[t.r])), encode_srgb(modulate_linear(c.g, decode[t.g])),
          encode_srgb(modulate_linear(c.b, decode[t.b])), modulate(c.a, t.a)};
}

inline Rgba8 textured_color(const RasterState& state, const LinearColor& c, std::int64_t u, std::int64_t v) {
  return textured_color(state, c, texel_at(state, u, v));
}

// The colour of a fragment from its 16.16 varyings (raster_types.h's order):
// the flat colour or the interpolated one, times the texel sample(u, v) gives:
// texel_at's, or that of a sampler a rasterizer chose for the draw (the span
// loop's nearest fast path, texture_sampler.h), which must return the same texel.
template <class Sample>
inline Rgba8 fragment_color(const RasterState& state, const std::int64_t varyings[max_varyings], Sample&& sample) {
  if (state.flat && !state.texture) return state.flat_color;
  const LinearColor c =
      state.flat ? state.flat_linear
                 : linear_color(varyings[varying_r], varyings[varying_g], varyings[varying_b], varyings[varying_a]);
  if (!state.texture) return encode_srgb(c);
  return textured_color(state, c, sample(varyings[varying_u], varyings[varying_v]));
}

inline Rgba8 fragment_color(const RasterState& state, const std::int64_t varyings[max_varyings]) {
  return fragment_color(state, varyings, [&](std::int64_t u, std::int64_t v) { return texel_at(state, u, v); });
}

// Whether a draw's fragments take the blended path: alpha-tested or blended.
// Opaque draws keep the path that tests and writes depth before shading.
inline bool blends(const RasterState& state) { return state.blend != BlendMode::opaque || state.alpha_threshold != 0; }

// A blended or alpha-tested fragment at logical pixel (px, py), colour pixel p
// and depth d (nullptr: no depth test). The depth test comes first, but depth
// is written only once the alpha test has kept the fragment, so a discarded
// fragment leaves the pixel as it was and hides nothing drawn later. The blend
// reads the stored pixel decoded to 8 bits (565 by bit replication); dither
// follows the blend, as part of the encoding.
template <class Codec, class Depth, class Shade>
bool write_blended_fragment(const RasterState& state, const RasterTarget& target, std::int32_t px, std::int32_t py,
                            std::uint8_t* p, Depth* d, std::uint32_t z, Shade&& shade) {
  const Depth stored_z = stored_depth<Depth>(z);
  if (d && !depth_compare(state.depth_compare, stored_z, *d)) return false;
  Rgba8 c = shade();
  if (c.a < state.alpha_threshold) return false;
  if (d && state.depth_write) *d = stored_z;
  if (state.blend != BlendMode::opaque) c = blend(state.blend, c, Codec::decode(p));
  if (target.dither) c = pixel_codec::dither_565(c, px, py);
  Codec::encode(c, p);
  return true;
}

// Tests and writes one fragment at logical pixel (px, py), which must lie inside
// target.bounds; shade() gives its colour and is called only when the depth test
// passes. Returns whether the pixel was written. For primitives of a few pixels
// (lines, points); triangle spans walk their rows with their own pointers.
template <class Codec, class Depth, class Shade>
bool write_fragment(const RasterState& state, const RasterTarget& target, std::int32_t px, std::int32_t py,
                    std::uint32_t z, Shade&& shade) {
  const std::int64_t sx = px - target.origin_x, sy = py - target.origin_y;
  std::uint8_t* p = target.color + sy * target.color_stride + sx * Codec::bytes;
  Depth* d = target.depth && state.depth_test ? reinterpret_cast<Depth*>(target.depth + sy * target.depth_stride) + sx
                                              : nullptr;
  if (blends(state)) return write_blended_fragment<Codec>(state, target, px, py, p, d, z, shade);
  if (d && !depth_pass(state, d, z)) return false;
  Rgba8 c = shade();
  if (target.dither) c = pixel_codec::dither_565(c, px, py);
  Codec::encode(c, p);
  return true;
}

}  // namespace facet::soft
