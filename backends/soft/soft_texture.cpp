#include "backends/soft/soft_texture.h"

#include <algorithm>
#include <cstring>

#include "backends/soft/texture_sampler.h"
#include "runtime/backend/mipmaps.h"
#include "runtime/backend/validate.h"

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
    w = next_mip_size(w);
    h = next_mip_size(h);
  }
  return offset;
}

// Each level from the one above, by the shared rule (runtime/backend/mipmaps.h).
void build_mipmaps(SoftTexture& t) {
  static_assert(sizeof(Rgba8) == 4, "an Rgba8 is the four bytes of an rgba8 texel");
  for (std::uint32_t k = 1; k < t.level_count; ++k) {
    const MipLevel& src = t.levels[k - 1];
    const MipLevel& dst = t.levels[k];
    switch (t.format) {
      case TextureFormat::rgba8:
        reduce_mip_level(t.format, &t.rgba8[src.offset], src.width, src.height, &t.rgba8[dst.offset]);
        break;
      case TextureFormat::rgb565:
        reduce_mip_level(t.format, &t.rgb565[src.offset], src.width, src.height, &t.rgb565[dst.offset]);
        break;
      case TextureFormat::l8:
      case TextureFormat::la88: {
        const std::size_t n = t.format == TextureFormat::l8 ? 1 : 2;  // bytes a texel
        reduce_mip_level(t.format, &t.bytes8[src.offset * n], src.width, src.height, &t.bytes8[dst.offset * n]);
        break;
      }
    }
  }
}

}  // namespace

SoftTexture make_soft_texture(const TextureDesc& desc) {
  SoftTexture t;
  t.facts = texture_facts_of(desc);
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
  const std::size_t base_bytes = std::size_t(desc.width) * desc.height * texel_bytes(desc.format);
  // memcpy: the caller's pixels need no alignment, and RGB565 keeps its native-endian uint16s.
  void* base = nullptr;
  switch (desc.format) {
    case TextureFormat::rgba8:
      t.rgba8.resize(total);
      base = t.rgba8.data();
      break;
    case TextureFormat::rgb565:
      t.rgb565.resize(total);
      base = t.rgb565.data();
      break;
    case TextureFormat::l8:
      t.bytes8.resize(total);
      base = t.bytes8.data();
      break;
    case TextureFormat::la88:
      t.bytes8.resize(total * 2);
      base = t.bytes8.data();
      break;
  }
  std::memcpy(base, desc.pixels, base_bytes);
  build_mipmaps(t);
  return t;
}

void update_soft_texture(SoftTexture& t, const TextureUpdateDesc& update) {
  std::uint8_t* base = t.bytes8.data();
  if (t.format == TextureFormat::rgba8) base = reinterpret_cast<std::uint8_t*>(t.rgba8.data());
  if (t.format == TextureFormat::rgb565) base = reinterpret_cast<std::uint8_t*>(t.rgb565.data());
  const std::size_t texel = texel_bytes(t.format), row = std::size_t(update.width) * texel;
  const auto* from = static_cast<const std::uint8_t*>(update.pixels);
  for (std::uint32_t y = 0; y < update.height; ++y)
    std::memcpy(base + ((std::size_t(update.y) + y) * t.width + update.x) * texel, from + y * row, row);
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
