// A texture as the software backend keeps it: texels in the format they arrive
// in, rows top to bottom, a wrap mode per axis and the sampler's filters. RGB565
// stays 16 bits a texel (half the memory of RGBA8, the reason a device policy
// asks for it), L8 one byte and LA88 two; each is widened only when sampled
// (texture_sampler.h).
//
// With a mipmap filter the whole chain is built here, once, at creation: level
// k + 1 is max(1, floor(size_k / 2)) on each axis, every texel the rounded mean
// of a 2x2 box of level k (the box's second column or row clamped to the last
// one where level k is 1 wide or high; an odd size's last column or row takes
// no part, as in a plain 2x2 reduction). The mean is taken channel by channel on
// the stored values (565's 5- and 6-bit fields, sRGB-encoded bytes undecoded),
// as the colour pipeline asks (docs/COLOR-PIPELINE.md), so the GLES2 backend
// can match it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "backends/soft/color_pipeline.h"
#include "runtime/backend/backend.h"
#include "runtime/backend/pixel_format.h"
#include "runtime/backend/validate.h"

namespace facet::soft {

// 8192 (validate.h's largest texture side) halves to 1 in 13 steps.
constexpr std::uint32_t max_mip_levels = 14;

struct MipLevel {
  std::uint32_t width = 0, height = 0;
  std::size_t offset = 0;  // index of the level's first texel in the texel vector
};

struct SoftTexture {
  TextureFacts facts;                   // what the contract's checks read (validate.h)
  std::uint32_t width = 0, height = 0;  // level 0
  TextureFormat format = TextureFormat::rgba8;
  TextureWrapMode wrap_s = TextureWrapMode::repeat;  // along u (columns)
  TextureWrapMode wrap_t = TextureWrapMode::repeat;  // along v (rows)
  TextureFilter mag_filter = TextureFilter::nearest;
  TextureFilter min_filter = TextureFilter::nearest;
  MipmapFilter mipmap_filter = MipmapFilter::none;
  // True when every lookup is nearest on level 0 (the defaults): the rasterizers
  // then skip level selection and take the nearest sampler directly.
  bool nearest_only = true;
  // Stored 8-bit value -> linear 0.16 (color_pipeline.h), by the colour space.
  const std::uint32_t* decode = nullptr;
  MipLevel levels[max_mip_levels];
  std::uint32_t level_count = 1;  // 1 without a mipmap filter
  // Exactly one of these holds texels, every level one after the other.
  std::vector<Rgba8> rgba8;           // rgba8
  std::vector<std::uint16_t> rgb565;  // rgb565
  std::vector<std::uint8_t> bytes8;   // l8 (l a texel) and la88 (l, a a texel)

  // Memory the texels take, mipmaps included.
  std::size_t bytes() const {
    return rgba8.size() * sizeof(Rgba8) + rgb565.size() * sizeof(std::uint16_t) + bytes8.size();
  }
};

// Copies the texels of a validated descriptor (validate_texture_desc) and builds
// its mipmaps when desc.mipmap_filter is not none.
SoftTexture make_soft_texture(const TextureDesc& desc);

// Copies a validated update (validate_texture_update) of a dynamic texture into
// its level 0, row by row, where the texels already are: no reallocation.
void update_soft_texture(SoftTexture& texture, const TextureUpdateDesc& update);

}  // namespace facet::soft
