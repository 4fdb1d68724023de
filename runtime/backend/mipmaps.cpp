#include "runtime/backend/mipmaps.h"

#include <algorithm>
#include <cstddef>

namespace facet {
namespace {

// The rounded mean of four stored channel values.
std::uint32_t mean4(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  return (a + b + c + d + 2) >> 2;
}

std::uint16_t mean565(std::uint16_t a, std::uint16_t b, std::uint16_t c, std::uint16_t d) {
  const auto field = [&](int shift, std::uint32_t mask) {
    return mean4((a >> shift) & mask, (b >> shift) & mask, (c >> shift) & mask, (d >> shift) & mask) << shift;
  };
  return std::uint16_t(field(11, 0x1F) | field(5, 0x3F) | field(0, 0x1F));
}

// Calls average(dst, s00, s10, s01, s11) with the texel indices of each texel of
// the level below and of its 2x2 box in src.
template <class Average>
void reduce(std::uint32_t src_width, std::uint32_t src_height, Average average) {
  const std::uint32_t width = next_mip_size(src_width), height = next_mip_size(src_height);
  for (std::uint32_t y = 0; y < height; ++y) {
    const std::size_t row0 = std::size_t(std::min(2 * y, src_height - 1)) * src_width;
    const std::size_t row1 = std::size_t(std::min(2 * y + 1, src_height - 1)) * src_width;
    for (std::uint32_t x = 0; x < width; ++x) {
      const std::size_t x0 = std::min(2 * x, src_width - 1), x1 = std::min(2 * x + 1, src_width - 1);
      average(std::size_t(y) * width + x, row0 + x0, row0 + x1, row1 + x0, row1 + x1);
    }
  }
}

// Formats of `channels` bytes a texel, each channel averaged alone.
void reduce_bytes(const std::uint8_t* src, std::uint32_t w, std::uint32_t h, std::uint8_t* dst, std::size_t channels) {
  reduce(w, h, [&](std::size_t o, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    for (std::size_t i = 0; i < channels; ++i)
      dst[o * channels + i] = std::uint8_t(
          mean4(src[a * channels + i], src[b * channels + i], src[c * channels + i], src[d * channels + i]));
  });
}

}  // namespace

void reduce_mip_level(TextureFormat format, const void* src, std::uint32_t src_width, std::uint32_t src_height,
                      void* dst) {
  switch (format) {
    case TextureFormat::rgba8:
      return reduce_bytes(static_cast<const std::uint8_t*>(src), src_width, src_height, static_cast<std::uint8_t*>(dst),
                          4);
    case TextureFormat::la88:
      return reduce_bytes(static_cast<const std::uint8_t*>(src), src_width, src_height, static_cast<std::uint8_t*>(dst),
                          2);
    case TextureFormat::l8:
      return reduce_bytes(static_cast<const std::uint8_t*>(src), src_width, src_height, static_cast<std::uint8_t*>(dst),
                          1);
    case TextureFormat::rgb565: {
      const auto* s = static_cast<const std::uint16_t*>(src);
      auto* out = static_cast<std::uint16_t*>(dst);
      reduce(src_width, src_height, [&](std::size_t o, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
        out[o] = mean565(s[a], s[b], s[c], s[d]);
      });
      return;
    }
  }
}

}  // namespace facet
