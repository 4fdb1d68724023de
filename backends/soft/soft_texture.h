// A texture as the software backend keeps it: texels in the format they arrive
// in, rows top to bottom, and a wrap mode per axis. RGB565 stays 16 bits a texel
// (half the memory of RGBA8, the reason a device policy asks for it) and is
// widened only when sampled (texture_sampler.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "runtime/render/backend.h"
#include "runtime/render/pixel_format.h"

namespace facet::soft {

struct SoftTexture {
  std::uint32_t width = 0, height = 0;
  TextureFormat format = TextureFormat::rgba8;
  TextureWrapMode wrap_s = TextureWrapMode::repeat;  // along u (columns)
  TextureWrapMode wrap_t = TextureWrapMode::repeat;  // along v (rows)
  std::vector<Rgba8> rgba8;           // width * height texels when format is rgba8, else empty
  std::vector<std::uint16_t> rgb565;  // width * height texels when format is rgb565, else empty

  std::size_t bytes() const { return rgba8.size() * sizeof(Rgba8) + rgb565.size() * sizeof(std::uint16_t); }
};

// Copies the texels of a validated descriptor (validate_texture_desc).
SoftTexture make_soft_texture(const TextureDesc& desc);

}  // namespace facet::soft
