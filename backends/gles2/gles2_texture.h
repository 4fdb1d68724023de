// A texture as GL ES 2.0 samples it: its stored values uploaded as they are
// (RGBA8, RGB565, L8, LA88 are all ES 2.0 formats), each mipmap level built on
// the CPU by the rule both backends share (runtime/backend/mipmaps.h).
// Without OES_texture_npot a texture whose sides are not powers of two may only
// clamp and not mipmap: one that clamps loses its mipmaps, one that repeats is
// resized to the next powers of two (bilinear on stored values, as RGBA8). One
// larger than the driver's limit is halved until it fits.
#pragma once

#include <GLES2/gl2.h>

#include <cstdint>
#include <string>
#include <vector>

#include "backends/gles2/gl_caps.h"
#include "runtime/backend/backend.h"
#include "runtime/core/error.h"

namespace facet::gles2 {

// The CPU copy, kept to upload again after a context loss.
struct TextureData {
  std::vector<std::uint8_t> pixels;
  TextureDesc desc;  // pixels and label point into this record, not the caller's
  std::string label;
};

struct GpuTexture {
  GLuint texture = 0;
  std::uint32_t width = 0, height = 0;  // as uploaded
  bool resized = false;
  std::size_t bytes = 0;
};

// A descriptor validate_texture_desc accepted (Backend::create_texture), copied.
Result<TextureData> copy_texture(const TextureDesc& desc);
Result<GpuTexture> upload_texture(const TextureData& data, const GlCaps& caps, float max_anisotropy);
void release(GpuTexture& texture);
// A validated update of a dynamic texture (validate_texture_update): into the
// CPU copy where there is one, and by glTexSubImage2D into the GL texture where
// it is live (a lost one goes up again from the copy). unsupported for a texture
// resized at upload, whose texels are no longer where the update puts them.
Status update_texels(TextureData& data, const GpuTexture& gpu, const TextureUpdateDesc& update);

// Texels as 8-bit RGBA, resampled to width x height with GL's bilinear filter
// (texel centres at half-integers, clamped at the edges). Exposed for tests.
std::vector<std::uint8_t> resample_rgba8(const std::vector<std::uint8_t>& rgba, std::uint32_t width,
                                         std::uint32_t height, std::uint32_t to_width, std::uint32_t to_height);

}  // namespace facet::gles2
