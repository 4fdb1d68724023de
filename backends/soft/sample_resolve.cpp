#include "backends/soft/sample_resolve.h"

#include <bit>

#include "runtime/backend/pixel_codec.h"
#include "runtime/core/check.h"

namespace facet::soft {

PixelFormat sample_format(PixelFormat target) { return bytes_per_pixel(target) == 4 ? target : PixelFormat::argb8888; }

namespace {

// One row of pixels from its k rows of samples: sums of k x k channels, shifted
// by log2(k * k) with rounding.
template <class In, class Out>
void resolve_row(const std::uint8_t* samples, std::int32_t sample_stride, int k, std::uint8_t* out, std::int32_t px,
                 std::int32_t py, std::int32_t width, bool dither) {
  const int shift = 2 * std::countr_zero(unsigned(k));
  const std::uint32_t half = 1u << (shift - 1);
  for (std::int32_t i = 0; i < width; ++i, out += Out::bytes) {
    std::uint32_t r = 0, g = 0, b = 0, a = 0;
    for (int sy = 0; sy < k; ++sy) {
      const std::uint8_t* s = samples + std::int64_t(sy) * sample_stride + std::int64_t(i) * k * In::bytes;
      for (int sx = 0; sx < k; ++sx, s += In::bytes) {
        const Rgba8 c = In::decode(s);
        r += c.r, g += c.g, b += c.b, a += c.a;
      }
    }
    Rgba8 c{std::uint8_t((r + half) >> shift), std::uint8_t((g + half) >> shift), std::uint8_t((b + half) >> shift),
            std::uint8_t((a + half) >> shift)};
    if constexpr (Out::bytes == 2) {
      if (dither) c = pixel_codec::dither_565(c, px + i, py);
    }
    Out::encode(c, out);
  }
}

}  // namespace

void resolve_samples(const std::uint8_t* samples, std::int32_t sample_stride, PixelFormat samples_format, int k,
                     std::uint8_t* out, std::int32_t out_stride, PixelFormat out_format, const Rect& pixels,
                     bool dither) {
  auto resolve_from = [&](auto in) {
    pixel_codec::with_pixel_codec(out_format, [&](auto to) {
      using In = decltype(in);
      using Out = decltype(to);
      for (std::int32_t y = 0; y < pixels.height; ++y)
        resolve_row<In, Out>(samples + std::int64_t(y) * k * sample_stride, sample_stride, k,
                             out + std::int64_t(y) * out_stride, pixels.x, pixels.y + y, pixels.width, dither);
    });
  };
  // Samples are only ever in the formats sample_format() gives.
  using pixel_codec::PixelCodec;
  switch (samples_format) {
    case PixelFormat::argb8888: return resolve_from(PixelCodec<PixelFormat::argb8888>{});
    case PixelFormat::xrgb8888: return resolve_from(PixelCodec<PixelFormat::xrgb8888>{});
    case PixelFormat::abgr8888: return resolve_from(PixelCodec<PixelFormat::abgr8888>{});
    default: FACET_CHECK(false, "resolve_samples: samples are not in an 8-bit format");
  }
}

}  // namespace facet::soft
