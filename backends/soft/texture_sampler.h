// Texture storage and sampling of the software backend: RGBA8 texels, rows top to
// bottom, texcoord (0, 0) at the first texel of the first row (as glTF has it, with
// no flip). Nearest filtering with repeat wrapping, in integers; the full sampler
// (bilinear, mipmaps, wrap modes, formats) is the material model's work (issue 5).
#pragma once

#include <cstdint>
#include <vector>

#include "backends/soft/raster_types.h"
#include "runtime/render/pixel_format.h"

namespace facet::soft {

struct SoftTexture {
  std::uint32_t width = 0, height = 0;
  std::vector<Rgba8> texels;
};

// u, v in 16.16 texture units (1.0 = one texture width); repeat wrapping.
inline Rgba8 sample_nearest_repeat(const SoftTexture& t, std::int64_t u, std::int64_t v) {
  const std::int64_t w = t.width, h = t.height;
  const std::int64_t x = ((u * w) >> varying_frac_bits) % w;
  const std::int64_t y = ((v * h) >> varying_frac_bits) % h;
  return t.texels[std::size_t((y < 0 ? y + h : y) * w + (x < 0 ? x + w : x))];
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
