// Nearest-texel sampling of the software backend's textures (book 4.6), in
// integers: texcoords in 16.16 texture units (1.0 = the texture's width or
// height) pick texel floor(u * width), floor(v * height); texcoord (0, 0) is the
// first texel of the first row, as glTF has it, with no flip. The texel index is
// then wrapped per axis as GL does for GL_NEAREST:
//   repeat           i mod size
//   clamp_to_edge    i clamped to [0, size - 1]
//   mirrored_repeat  p = i mod 2 size; p < size ? p : 2 size - 1 - p
//                    (book 4.6 listing 4.13's "mosaic" tiling; GL 4.6 8.14.2)
// RGB565 texels widen to RGBA8 by bit replication, as the PNG writer and every
// 565 decoder in facet do (pixel_codec.h), with alpha 255. Filtering and
// mipmaps come with the material model (issue 5).
#pragma once

#include <algorithm>
#include <cstdint>

#include "backends/soft/raster_types.h"
#include "backends/soft/soft_texture.h"
#include "runtime/render/pixel_codec.h"

namespace facet::soft {

// i mod size, in [0, size), for any sign of i.
inline std::int64_t positive_mod(std::int64_t i, std::int64_t size) {
  const std::int64_t m = i % size;
  return m < 0 ? m + size : m;
}

// A texel index (any integer) wrapped into [0, size).
inline std::int64_t wrap_texel_index(TextureWrapMode mode, std::int64_t i, std::int64_t size) {
  switch (mode) {
    case TextureWrapMode::clamp_to_edge: return std::clamp<std::int64_t>(i, 0, size - 1);
    case TextureWrapMode::mirrored_repeat: {
      const std::int64_t p = positive_mod(i, 2 * size);
      return p < size ? p : 2 * size - 1 - p;
    }
    case TextureWrapMode::repeat: break;
  }
  return positive_mod(i, size);
}

// The texel at row y, column x (both inside the texture), as RGBA8.
inline Rgba8 fetch_texel(const SoftTexture& t, std::int64_t x, std::int64_t y) {
  const std::size_t i = std::size_t(y * t.width + x);
  if (t.format == TextureFormat::rgba8) return t.rgba8[i];
  const std::uint16_t v = t.rgb565[i];
  return {pixel_codec::high5(v), pixel_codec::green6(v), pixel_codec::low5(v), 0xFF};
}

// u, v in 16.16 texture units.
inline Rgba8 sample_nearest(const SoftTexture& t, std::int64_t u, std::int64_t v) {
  const std::int64_t w = t.width, h = t.height;
  // >> on a negative value floors (C++20), so u = -0.25 of a 4-texel row is texel -1.
  const std::int64_t x = wrap_texel_index(t.wrap_s, (u * w) >> varying_frac_bits, w);
  const std::int64_t y = wrap_texel_index(t.wrap_t, (v * h) >> varying_frac_bits, h);
  return fetch_texel(t, x, y);
}

// a * b / 255, rounded, for 8-bit channels.
inline std::uint8_t modulate(std::uint8_t a, std::uint8_t b) {
  const std::uint32_t p = std::uint32_t(a) * b;
  return std::uint8_t((p + 128 + ((p + 128) >> 8)) >> 8);
}

inline Rgba8 modulate(Rgba8 a, Rgba8 b) {
  return {modulate(a.r, b.r), modulate(a.g, b.g), modulate(a.b, b.b), modulate(a.a, b.a)};
}

}  // namespace facet::soft
