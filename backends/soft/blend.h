// How a fragment's colour meets the pixel already in the target (BlendMode,
// runtime/backend/backend.h): straight alpha on the stored 8-bit channels, as
// decoded from the target's format, with no linearisation. Every product is
// divided by 255 with rounding to nearest, once per channel, so opaque sources
// and full-scale destinations come back exact. Integer arithmetic only.
#pragma once

#include <algorithm>
#include <cstdint>

#include "runtime/backend/backend.h"
#include "runtime/backend/pixel_format.h"

namespace facet::soft {

// p / 255 rounded to nearest for 0 <= p <= 255 * 255 (no ties: 255 is odd). The
// same rounding as modulate() in texture_sampler.h.
constexpr std::uint32_t div255(std::uint32_t p) { return (p + 128 + ((p + 128) >> 8)) >> 8; }

// The target's alpha after a fragment of alpha a covers it: a + dst_a (1 - a),
// GL's "over" for coverage. 255 stays 255, and a 0 target takes the fragment's a.
constexpr std::uint8_t cover_alpha(std::uint8_t a, std::uint8_t dst_a) {
  return std::uint8_t(a + div255(std::uint32_t(dst_a) * (255u - a)));
}

// src a + dst (1 - a) per colour channel, rounded once.
constexpr std::uint8_t mix(std::uint8_t src, std::uint8_t dst, std::uint8_t a) {
  return std::uint8_t(div255(std::uint32_t(src) * a + std::uint32_t(dst) * (255u - a)));
}

// src a + dst, saturating at 255.
constexpr std::uint8_t add_weighted(std::uint8_t src, std::uint8_t dst, std::uint8_t a) {
  return std::uint8_t(std::min<std::uint32_t>(div255(std::uint32_t(src) * a) + dst, 255u));
}

// The colour a blended fragment leaves: alpha blending mixes by the fragment's
// alpha, additive blending adds the colour weighted by it (effects, particles).
// In both the target's alpha follows cover_alpha(): additive light leaves a
// surface as covered as alpha blending would. Opaque returns src.
constexpr Rgba8 blend(BlendMode mode, Rgba8 src, Rgba8 dst) {
  switch (mode) {
    case BlendMode::opaque: return src;
    case BlendMode::alpha:
      return {mix(src.r, dst.r, src.a), mix(src.g, dst.g, src.a), mix(src.b, dst.b, src.a), cover_alpha(src.a, dst.a)};
    case BlendMode::additive:
      return {add_weighted(src.r, dst.r, src.a), add_weighted(src.g, dst.g, src.a), add_weighted(src.b, dst.b, src.a),
              cover_alpha(src.a, dst.a)};
  }
  return src;
}

}  // namespace facet::soft
