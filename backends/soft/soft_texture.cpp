#include "backends/soft/soft_texture.h"

#include <cstring>

namespace facet::soft {

SoftTexture make_soft_texture(const TextureDesc& desc) {
  SoftTexture t;
  t.width = desc.width;
  t.height = desc.height;
  t.format = desc.format;
  t.wrap_s = desc.wrap_s;
  t.wrap_t = desc.wrap_t;
  const std::size_t count = std::size_t(desc.width) * desc.height;
  // memcpy: the caller's pixels need no alignment, and RGB565 keeps its native-endian uint16s.
  if (desc.format == TextureFormat::rgb565) {
    t.rgb565.resize(count);
    std::memcpy(t.rgb565.data(), desc.pixels, count * sizeof(std::uint16_t));
  } else {
    t.rgba8.resize(count);
    std::memcpy(t.rgba8.data(), desc.pixels, count * sizeof(Rgba8));
  }
  return t;
}

}  // namespace facet::soft
