// The mipmap chain every backend builds at create_texture, from stored values
// (docs/MATERIALS.md, "Textures"): each level max(1, size / 2) per axis, each
// texel the rounded mean of its 2x2 box in the level above (the box's second
// column and row clamped to that level's last), channel by channel; RGB565
// field by field. One definition, so the software and GLES2 backends sample the
// same levels.
#pragma once

#include <cstdint>

#include "runtime/backend/backend_types.h"

namespace facet {

// The size of the next level along one axis.
constexpr std::uint32_t next_mip_size(std::uint32_t size) { return size / 2 > 0 ? size / 2 : 1; }

// Writes the level below `src` (src_width x src_height texels of `format`,
// tightly packed as TextureDesc's: rgba8 4 bytes, rgb565 one native uint16, l8
// 1 byte, la88 2 bytes a texel) into `dst`, next_mip_size of each axis.
void reduce_mip_level(TextureFormat format, const void* src, std::uint32_t src_width, std::uint32_t src_height,
                      void* dst);

}  // namespace facet
