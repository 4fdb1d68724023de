#include "backends/soft/soft_texture.h"

#include <algorithm>
#include <cstring>

#include "backends/soft/texture_sampler.h"
#include "runtime/render/validate.h"

namespace facet::soft {
namespace {

// Sizes and offsets of every level; returns the texel count of them all.
std::size_t lay_out_levels(SoftTexture& t, bool mipmapped) {
  std::uint32_t w = t.width, h = t.height;
  std::size_t offset = 0;
  t.level_count = 0;
  while (true) {
    t.levels[t.level_count++] = {w, h, offset};
    offset += std::size_t(w) * h;
    if (!mipmapped || (w == 1 && h == 1)) break;
    w = std::max<std::uint32_t>(1, w / 2);
    h = std::max<std::uint32_t>(1, h / 2);
  }
  return offset;
}

// The rounded mean of four stored channel values.
std::uint32_t mean4(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) { return (a + b + c + d + 2) >> 2; }

// Calls average(dst, s00, s10, s01, s11) with the texel indices of each texel of
// dst and its 2x2 box in src (second column/row clamped to src's last).
template <class Average>
void reduce_level(const MipLevel& src, const MipLevel& dst, Average average) {
  for (std::uint32_t y = 0; y < dst.height; ++y) {
    const std::size_t row0 = src.offset + std::size_t(std::min(2 * y, src.height - 1)) * src.width;
    const std::size_t row1 = src.offset + std::size_t(std::min(2 * y + 1, src.height - 1)) * src.width;
    for (std::uint32_t x = 0; x < dst.width; ++x) {
      const std::size_t x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
      average(dst.offset + std::size_t(y) * dst.width + x, row0 + x0, row0 + x1, row1 + x0, row1 + x1);
    }
  }
}

std::uint16_t mean565(std::uint16_t a, std::uint16_t b, std::uint16_t c, std::uint16_t d) {
  auto field = [&](int shift, std::uint32_t mask) {
    return mean4((a >> shift) & mask, (b >> shift) & mask, (c >> shift) & mask, (d >> shift) & mask) << shift;
  };
  return std::uint16_t(field(11, 0x1F) | field(5, 0x3F) | field(0, 0x1F));
}

void build_mipmaps(SoftTexture& t) {
  for (std::uint32_t k = 1; k < t.level_count; ++k) {
    const MipLevel& src = t.levels[k - 1];
    const MipLevel& dst = t.levels[k];
    switch (t.format) {
      case TextureFormat::rgba8:
        reduce_level(src, dst, [&](std::size_t o, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
          const Rgba8 *pa = &t.rgba8[a], *pb = &t.rgba8[b], *pc = &t.rgba8[c], *pd = &t.rgba8[d];
          t.rgba8[o] = {std::uint8_t(mean4(pa->r, pb->r, pc->r, pd->r)), std::uint8_t(mean4(pa->g, pb->g, pc->g, pd->g)),
                        std::uint8_t(mean4(pa->b, pb->b, pc->b, pd->b)), std::uint8_t(mean4(pa->a, pb->a, pc->a, pd->a))};
        });
        break;
      case TextureFormat::rgb565:
        reduce_level(src, dst, [&](std::size_t o, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
          t.rgb565[o] = mean565(t.rgb565[a], t.rgb565[b], t.rgb565[c], t.rgb565[d]);
        });
        break;
      case TextureFormat::l8:
      case TextureFormat::la88: {
        const std::size_t n = t.format == TextureFormat::l8 ? 1 : 2;  // channels a texel
        reduce_level(src, dst, [&](std::size_t o, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
          const std::uint8_t* p = t.bytes8.data();
          for (std::size_t i = 0; i < n; ++i)
            t.bytes8[o * n + i] = std::uint8_t(mean4(p[a * n + i], p[b * n + i], p[c * n + i], p[d * n + i]));
        });
        break;
      }
    }
  }
}

}  // namespace

SoftTexture make_soft_texture(const TextureDesc& desc) {
  SoftTexture t;
  t.width = desc.width;
  t.height = desc.height;
  t.format = desc.format;
  t.wrap_s = desc.wrap_s;
  t.wrap_t = desc.wrap_t;
  t.mag_filter = desc.mag_filter;
  t.min_filter = desc.min_filter;
  t.mipmap_filter = desc.mipmap_filter;
  t.decode = desc.color_space == TextureColorSpace::linear ? linear_decode_table.data() : srgb_decode_table.data();
  t.nearest_only = desc.mag_filter == TextureFilter::nearest && desc.min_filter == TextureFilter::nearest &&
                   desc.mipmap_filter == MipmapFilter::none;
  const std::size_t total = lay_out_levels(t, desc.mipmap_filter != MipmapFilter::none);
  const std::size_t base_bytes = std::size_t(desc.width) * desc.height * texture_bytes_per_texel(desc.format);
  // memcpy: the caller's pixels need no alignment, and RGB565 keeps its native-endian uint16s.
  void* base = nullptr;
  switch (desc.format) {
    case TextureFormat::rgba8: t.rgba8.resize(total); base = t.rgba8.data(); break;
    case TextureFormat::rgb565: t.rgb565.resize(total); base = t.rgb565.data(); break;
    case TextureFormat::l8: t.bytes8.resize(total); base = t.bytes8.data(); break;
    case TextureFormat::la88: t.bytes8.resize(total * 2); base = t.bytes8.data(); break;
  }
  std::memcpy(base, desc.pixels, base_bytes);
  build_mipmaps(t);
  return t;
}

Rgba8 sample_filtered(const SoftTexture& t, std::int32_t lambda, std::int64_t u, std::int64_t v) {
  if (lambda <= 0) return sample_level(t, t.mag_filter, 0, u, v);
  const std::uint32_t last = t.level_count - 1;
  const std::int32_t half = 1 << (lod_frac_bits - 1);
  switch (t.mipmap_filter) {
    case MipmapFilter::none: return sample_level(t, t.min_filter, 0, u, v);
    case MipmapFilter::nearest:
      return sample_level(t, t.min_filter, std::min(std::uint32_t((lambda + half - 1) >> lod_frac_bits), last), u, v);
    case MipmapFilter::linear: break;
  }
  const auto d = std::uint32_t(lambda >> lod_frac_bits);
  if (d >= last) return sample_level(t, t.min_filter, last, u, v);
  const auto f = std::uint32_t(lambda & ((1 << lod_frac_bits) - 1));
  return lerp_texels(sample_level(t, t.min_filter, d, u, v), sample_level(t, t.min_filter, d + 1, u, v), f);
}

}  // namespace facet::soft
