// Texture sampling of the software backend (book 4.6), in integers. Texcoords
// are 16.16 texture units (1.0 = the level's width or height); texcoord (0, 0)
// is the first texel of the first row, as glTF has it, with no flip.
//
// Nearest picks texel floor(u * width), floor(v * height). Bilinear, as GL:
// texel centres sit at half-integers, so the sample point is u * width - 0.5;
// its integer part is the first of two taps per axis and its fraction, cut to
// 8 bits (GL ES 2.0 asks for at least 4 sub-texel bits), weighs them. Each of
// the four taps is wrapped on its own, per axis, as GL does:
//   repeat           i mod size
//   clamp_to_edge    i clamped to [0, size - 1]
//   mirrored_repeat  p = i mod 2 size; p < size ? p : 2 size - 1 - p
//                    (book 4.6 listing 4.13's "mosaic" tiling; GL 4.6 8.14.2)
// The weighted sum (weights sum to 2^16) is rounded to nearest, halves up.
//
// Texels widen to RGBA8 before filtering: RGB565 by bit replication, as the PNG
// writer and every 565 decoder in facet do (pixel_codec.h), with alpha 255; L8
// to (l, l, l, 255); LA88 to (l, l, l, a). Filtering works on the stored,
// sRGB-encoded values; decoding comes after (the colour pipeline,
// docs/COLOR-PIPELINE.md).
//
// Levels of detail: lambda (log2 of the texel footprint of a pixel, 8.8 fixed
// point, from texture_lod.h) picks the magnification filter on level 0 when
// lambda <= 0, else the minification filter on level 0 (no mipmaps), on level
// round(lambda) with halves down (nearest mipmap, GL's ceil(lambda + 1/2) - 1), or
// on levels floor(lambda) and the next, blended by lambda's 8-bit fraction
// (linear mipmap; trilinear with a linear min filter), levels clamped to the last.
#pragma once

#include <algorithm>
#include <cstdint>

#include "backends/soft/raster_types.h"
#include "backends/soft/soft_texture.h"
#include "runtime/backend/pixel_codec.h"

namespace facet::soft {

// Fraction bits of a level of detail (lambda).
constexpr int lod_frac_bits = 8;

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

// The texel at row y, column x (both inside the level), as RGBA8.
inline Rgba8 fetch_texel(const SoftTexture& t, const MipLevel& level, std::int64_t x, std::int64_t y) {
  const std::size_t i = level.offset + std::size_t(y * level.width + x);
  switch (t.format) {
    case TextureFormat::rgba8: return t.rgba8[i];
    case TextureFormat::l8: return {t.bytes8[i], t.bytes8[i], t.bytes8[i], 0xFF};
    case TextureFormat::la88: return {t.bytes8[2 * i], t.bytes8[2 * i], t.bytes8[2 * i], t.bytes8[2 * i + 1]};
    case TextureFormat::rgb565: break;
  }
  const std::uint16_t v = t.rgb565[i];
  return {pixel_codec::high5(v), pixel_codec::green6(v), pixel_codec::low5(v), 0xFF};
}

inline Rgba8 fetch_texel(const SoftTexture& t, std::int64_t x, std::int64_t y) {
  return fetch_texel(t, t.levels[0], x, y);
}

// u, v in 16.16 texture units.
inline Rgba8 sample_nearest(const SoftTexture& t, const MipLevel& level, std::int64_t u, std::int64_t v) {
  const std::int64_t w = level.width, h = level.height;
  // >> on a negative value floors (C++20), so u = -0.25 of a 4-texel row is texel -1.
  const std::int64_t x = wrap_texel_index(t.wrap_s, (u * w) >> varying_frac_bits, w);
  const std::int64_t y = wrap_texel_index(t.wrap_t, (v * h) >> varying_frac_bits, h);
  return fetch_texel(t, level, x, y);
}

inline Rgba8 sample_nearest(const SoftTexture& t, std::int64_t u, std::int64_t v) {
  return sample_nearest(t, t.levels[0], u, v);
}

// The nearest sampler's fast path, chosen once per draw instead of switching on
// the wrap modes per texel: an RGBA8 texture sampled nearest on level 0 with
// both axes repeating and power-of-two sizes, where i mod size is i & (size - 1)
// (two's complement, so negative texcoords wrap as positive_mod does). It gives
// exactly sample_nearest's texel.
struct RepeatPow2Nearest {
  const Rgba8* texels = nullptr;  // level 0
  std::int64_t width = 1, height = 1;

  static bool applies(const SoftTexture& t) {
    const auto pow2 = [](std::uint32_t n) { return n != 0 && (n & (n - 1)) == 0; };
    return t.nearest_only && t.format == TextureFormat::rgba8 && t.wrap_s == TextureWrapMode::repeat &&
           t.wrap_t == TextureWrapMode::repeat && pow2(t.levels[0].width) && pow2(t.levels[0].height);
  }
  RepeatPow2Nearest() = default;
  explicit RepeatPow2Nearest(const SoftTexture& t)
      : texels(t.rgba8.data() + t.levels[0].offset), width(t.levels[0].width), height(t.levels[0].height) {}

  // u, v in 16.16 texture units.
  Rgba8 operator()(std::int64_t u, std::int64_t v) const {
    const std::int64_t x = ((u * width) >> varying_frac_bits) & (width - 1);
    const std::int64_t y = ((v * height) >> varying_frac_bits) & (height - 1);
    return texels[y * width + x];
  }
};

// One channel of four taps weighed by 8-bit fractions fx, fy.
inline std::uint8_t bilinear_channel(std::uint32_t c00, std::uint32_t c10, std::uint32_t c01, std::uint32_t c11,
                                     std::uint32_t fx, std::uint32_t fy) {
  const std::uint32_t top = c00 * (256 - fx) + c10 * fx, bottom = c01 * (256 - fx) + c11 * fx;
  return std::uint8_t((top * (256 - fy) + bottom * fy + (1u << 15)) >> 16);
}

// u, v in 16.16 texture units.
inline Rgba8 sample_bilinear(const SoftTexture& t, const MipLevel& level, std::int64_t u, std::int64_t v) {
  const std::int64_t w = level.width, h = level.height;
  const std::int64_t half = std::int64_t(1) << (varying_frac_bits - 1);
  const std::int64_t su = u * w - half, sv = v * h - half;  // 16.16 texels, centres at integers
  const std::int64_t x0 = su >> varying_frac_bits, y0 = sv >> varying_frac_bits;
  const auto fx = std::uint32_t((su >> (varying_frac_bits - 8)) & 0xFF);
  const auto fy = std::uint32_t((sv >> (varying_frac_bits - 8)) & 0xFF);
  const std::int64_t xa = wrap_texel_index(t.wrap_s, x0, w), xb = wrap_texel_index(t.wrap_s, x0 + 1, w);
  const std::int64_t ya = wrap_texel_index(t.wrap_t, y0, h), yb = wrap_texel_index(t.wrap_t, y0 + 1, h);
  const Rgba8 c00 = fetch_texel(t, level, xa, ya), c10 = fetch_texel(t, level, xb, ya);
  const Rgba8 c01 = fetch_texel(t, level, xa, yb), c11 = fetch_texel(t, level, xb, yb);
  return {bilinear_channel(c00.r, c10.r, c01.r, c11.r, fx, fy), bilinear_channel(c00.g, c10.g, c01.g, c11.g, fx, fy),
          bilinear_channel(c00.b, c10.b, c01.b, c11.b, fx, fy), bilinear_channel(c00.a, c10.a, c01.a, c11.a, fx, fy)};
}

inline Rgba8 sample_level(const SoftTexture& t, TextureFilter filter, std::uint32_t level, std::int64_t u,
                          std::int64_t v) {
  return filter == TextureFilter::linear ? sample_bilinear(t, t.levels[level], u, v)
                                         : sample_nearest(t, t.levels[level], u, v);
}

// a + (b - a) f / 256 per channel, rounded, halves up.
inline Rgba8 lerp_texels(Rgba8 a, Rgba8 b, std::uint32_t f) {
  auto mix = [f](std::uint32_t x, std::uint32_t y) { return std::uint8_t((x * (256 - f) + y * f + 128) >> 8); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

// The filtered texel at (u, v) (16.16 texture units) for level of detail lambda
// (8.8): magnification, the mipmap filters. Out of line (soft_texture.cpp), so
// that sample_texture's nearest path stays small enough to inline into the span
// loops.
Rgba8 sample_filtered(const SoftTexture& t, std::int32_t lambda, std::int64_t u, std::int64_t v);

// The texel at (u, v) (16.16 texture units) for level of detail lambda (8.8).
[[gnu::always_inline]] inline Rgba8 sample_texture(const SoftTexture& t, std::int32_t lambda, std::int64_t u,
                                                   std::int64_t v) {
  if (t.nearest_only) return sample_nearest(t, u, v);
  return sample_filtered(t, lambda, u, v);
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
