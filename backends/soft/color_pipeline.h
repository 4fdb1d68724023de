// The colour pipeline of the software backend (docs/MATERIALS.md, "Colour
// pipeline"), in integers, with two constant tables instead of pow per pixel:
//   lighting works in linear light; a fragment's linear colour is 8.4 fixed
//   point (0..4080 = 0..1, the 16.16 colour varying shifted right 12);
//   a colour texel is filtered on its stored (sRGB-encoded) 8-bit values and
//   only then decoded to linear 0.16 (0..65536 = 0..1), the GL ES 2.0 way
//   without sRGB extensions, which the GLES2 backend can match exactly;
//   the linear result is encoded to 8-bit sRGB for the target by table;
//   alpha is linear throughout and never encoded.
// Blending and mipmap generation work on stored values (blend.h, soft_texture.h).
// The tables come from the exact sRGB transfer functions (IEC 61966-2-1),
// evaluated by the compiler in double precision (constexpr), so every CPU,
// float or fixed-point build, gets the same bytes; white times any texel t
// encodes back to t exactly (tests/soft/color_pipeline_test.cpp).
#pragma once

#include <array>
#include <cstdint>

#include "runtime/backend/pixel_format.h"

namespace facet::soft {

// Linear colour, 8.4 fixed point.
constexpr int linear_frac_bits = 4;
constexpr std::int32_t linear_one = 255 << linear_frac_bits;  // 4080
// Decoded texels, 0.16 fixed point (65536 = 1.0).
constexpr std::int32_t decoded_one = 1 << 16;

// Linear 8.4 -> sRGB 8-bit, rounded to nearest (color_pipeline.cpp builds it).
extern const std::array<std::uint8_t, linear_one + 1> srgb_encode_table;
// sRGB 8-bit -> linear 0.16, and the identity 8-bit -> 0.16 for linear textures.
extern const std::array<std::uint32_t, 256> srgb_decode_table;
extern const std::array<std::uint32_t, 256> linear_decode_table;

// A fragment's colour before encoding: linear 8.4 rgb, 8-bit alpha.
struct LinearColor {
  std::int32_t r = 0, g = 0, b = 0;
  std::uint8_t a = 255;
};

// A 16.16 colour varying (0..255, linear) as linear 8.4, rounded and clamped.
// One unsigned compare tells an in-range value (nearly every fragment) from
// one to clamp, so the clamp costs a predicted branch, not two selects.
inline std::int32_t linear_from_varying(std::int64_t v) {
  const std::int64_t l = (v + (1 << 11)) >> 12;
  if (std::uint64_t(l) > std::uint64_t(linear_one)) [[unlikely]]
    return l < 0 ? 0 : linear_one;
  return std::int32_t(l);
}

// Linear 8.4 times a decoded texel (0.16), rounded: linear 8.4 again.
inline std::int32_t modulate_linear(std::int32_t linear, std::uint32_t decoded) {
  return std::int32_t((std::uint32_t(linear) * decoded + (1u << 15)) >> 16);
}

inline std::uint8_t encode_srgb(std::int32_t linear) { return srgb_encode_table[std::uint32_t(linear)]; }

// The encoded colour of a linear one, alpha as it is.
inline Rgba8 encode_srgb(const LinearColor& c) { return {encode_srgb(c.r), encode_srgb(c.g), encode_srgb(c.b), c.a}; }

}  // namespace facet::soft
