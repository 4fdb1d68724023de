#include "backends/gles2/gles2_texture.h"

#include <GLES2/gl2ext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

#include "runtime/backend/mipmaps.h"
#include "runtime/backend/validate.h"

namespace facet::gles2 {
namespace {

struct GlFormat {
  GLenum format, type;
};

GlFormat gl_format(TextureFormat f) {
  switch (f) {
    case TextureFormat::rgba8: return {GL_RGBA, GL_UNSIGNED_BYTE};
    case TextureFormat::rgb565: return {GL_RGB, GL_UNSIGNED_SHORT_5_6_5};  // a native-endian u16, as TextureDesc's
    case TextureFormat::l8: return {GL_LUMINANCE, GL_UNSIGNED_BYTE};
    case TextureFormat::la88: return {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE};
  }
  return {GL_RGBA, GL_UNSIGNED_BYTE};
}

GLenum gl_wrap(TextureWrapMode w) {
  switch (w) {
    case TextureWrapMode::repeat: return GL_REPEAT;
    case TextureWrapMode::clamp_to_edge: return GL_CLAMP_TO_EDGE;
    case TextureWrapMode::mirrored_repeat: return GL_MIRRORED_REPEAT;
  }
  return GL_REPEAT;
}

GLenum gl_min_filter(TextureFilter f, MipmapFilter m) {
  const bool linear = f == TextureFilter::linear;
  switch (m) {
    case MipmapFilter::none: return linear ? GL_LINEAR : GL_NEAREST;
    case MipmapFilter::nearest: return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipmapFilter::linear: return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
  }
  return GL_NEAREST;
}

bool power_of_two(std::uint32_t v) { return v != 0 && (v & (v - 1)) == 0; }
std::uint32_t next_power_of_two(std::uint32_t v) {
  std::uint32_t p = 1;
  while (p < v) p <<= 1;
  return p;
}

// Every format's stored values as RGBA8: 565 by bit replication, L as (l, l, l, 255).
std::vector<std::uint8_t> to_rgba8(const TextureData& t) {
  const std::uint32_t count = t.desc.width * t.desc.height;
  std::vector<std::uint8_t> out(std::size_t(count) * 4);
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint8_t* o = &out[std::size_t(i) * 4];
    switch (t.desc.format) {
      case TextureFormat::rgba8: std::copy_n(&t.pixels[std::size_t(i) * 4], 4, o); break;
      case TextureFormat::rgb565: {
        std::uint16_t v;
        std::copy_n(&t.pixels[std::size_t(i) * 2], 2, reinterpret_cast<std::uint8_t*>(&v));
        const std::uint32_t r = v >> 11, g = (v >> 5) & 0x3F, b = v & 0x1F;
        o[0] = std::uint8_t(r << 3 | r >> 2);
        o[1] = std::uint8_t(g << 2 | g >> 4);
        o[2] = std::uint8_t(b << 3 | b >> 2);
        o[3] = 0xFF;
        break;
      }
      case TextureFormat::l8:
        o[0] = o[1] = o[2] = t.pixels[i];
        o[3] = 0xFF;
        break;
      case TextureFormat::la88:
        o[0] = o[1] = o[2] = t.pixels[std::size_t(i) * 2];
        o[3] = t.pixels[std::size_t(i) * 2 + 1];
        break;
    }
  }
  return out;
}

// Halves an RGBA8 image (each texel the rounded mean of a 2x2 box, odd edges
// repeated), as many times as it takes to fit `limit`.
std::vector<std::uint8_t> shrink_to_fit(std::vector<std::uint8_t> rgba, std::uint32_t& w, std::uint32_t& h,
                                        std::uint32_t limit) {
  while (w > limit || h > limit) {
    const std::uint32_t nw = std::max(1u, w / 2), nh = std::max(1u, h / 2);
    std::vector<std::uint8_t> half(std::size_t(nw) * nh * 4);
    for (std::uint32_t y = 0; y < nh; ++y)
      for (std::uint32_t x = 0; x < nw; ++x)
        for (int c = 0; c < 4; ++c) {
          const auto at = [&](std::uint32_t sx, std::uint32_t sy) {
            return std::uint32_t(rgba[(std::size_t(std::min(sy, h - 1)) * w + std::min(sx, w - 1)) * 4 + c]);
          };
          const std::uint32_t sum =
              at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1);
          half[(std::size_t(y) * nw + x) * 4 + c] = std::uint8_t((sum + 2) / 4);
        }
    rgba.swap(half);
    w = nw;
    h = nh;
  }
  return rgba;
}

// Uploads `texels` (width x height of `format`) as level 0 and, with `mipmaps`,
// every level below it built by the software backend's rule
// (runtime/backend/mipmaps.h) rather than glGenerateMipmap's own filter. Returns
// the bytes uploaded.
std::size_t upload_levels(TextureFormat format, const std::uint8_t* texels, std::uint32_t width, std::uint32_t height,
                          bool mipmaps) {
  const GlFormat f = gl_format(format);
  const std::size_t bytes_per_texel = texel_bytes(format);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(f.format), GLsizei(width), GLsizei(height), 0, f.format, f.type, texels);
  std::size_t bytes = std::size_t(width) * height * bytes_per_texel;
  std::vector<std::uint8_t> above(texels, texels + bytes), below;
  for (GLint level = 1; mipmaps && (width > 1 || height > 1); ++level) {
    const std::uint32_t w = next_mip_size(width), h = next_mip_size(height);
    below.resize(std::size_t(w) * h * bytes_per_texel);
    reduce_mip_level(format, above.data(), width, height, below.data());
    glTexImage2D(GL_TEXTURE_2D, level, GLint(f.format), GLsizei(w), GLsizei(h), 0, f.format, f.type, below.data());
    bytes += below.size();
    above.swap(below);
    width = w;
    height = h;
  }
  return bytes;
}

void set_sampler(const TextureDesc& d, bool mipmaps, float anisotropy) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(gl_wrap(d.wrap_s)));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(gl_wrap(d.wrap_t)));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, d.mag_filter == TextureFilter::linear ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  GLint(gl_min_filter(d.min_filter, mipmaps ? d.mipmap_filter : MipmapFilter::none)));
  if (mipmaps && anisotropy > 1.0f) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
}

}  // namespace

std::vector<std::uint8_t> resample_rgba8(const std::vector<std::uint8_t>& rgba, std::uint32_t width,
                                         std::uint32_t height, std::uint32_t to_width, std::uint32_t to_height) {
  std::vector<std::uint8_t> out(std::size_t(to_width) * to_height * 4);
  const auto tap = [&](float s, std::uint32_t size, std::uint32_t& i0, std::uint32_t& i1) {
    const float p = std::clamp(s - 0.5f, 0.0f, float(size - 1));
    i0 = static_cast<std::uint32_t>(p);
    i1 = std::min(i0 + 1, size - 1);
    return p - float(i0);
  };
  for (std::uint32_t y = 0; y < to_height; ++y) {
    std::uint32_t y0, y1;
    const float fy = tap((float(y) + 0.5f) * float(height) / float(to_height), height, y0, y1);
    for (std::uint32_t x = 0; x < to_width; ++x) {
      std::uint32_t x0, x1;
      const float fx = tap((float(x) + 0.5f) * float(width) / float(to_width), width, x0, x1);
      for (int c = 0; c < 4; ++c) {
        const auto at = [&](std::uint32_t tx, std::uint32_t ty) {
          return float(rgba[(std::size_t(ty) * width + tx) * 4 + c]);
        };
        const float top = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * fx;
        const float bottom = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * fx;
        out[(std::size_t(y) * to_width + x) * 4 + c] = std::uint8_t(std::lround(top + (bottom - top) * fy));
      }
    }
  }
  return out;
}

Result<TextureData> copy_texture(const TextureDesc& desc) {
  TextureData t;
  t.desc = desc;
  t.label = desc.label ? desc.label : "(unnamed)";
  const std::size_t bytes = std::size_t(desc.width) * desc.height * texel_bytes(desc.format);
  try {
    const auto* p = static_cast<const std::uint8_t*>(desc.pixels);
    t.pixels.assign(p, p + bytes);
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::out_of_memory, "gles2: no memory to copy texture '" + t.label + "'");
  }
  t.desc.pixels = nullptr;
  t.desc.label = nullptr;
  return t;
}

Result<GpuTexture> upload_texture(const TextureData& t, const GlCaps& caps, float max_anisotropy) {
  const TextureDesc& d = t.desc;
  bool mipmaps = d.mipmap_filter != MipmapFilter::none;
  const bool npot = !power_of_two(d.width) || !power_of_two(d.height);
  const bool repeats = d.wrap_s != TextureWrapMode::clamp_to_edge || d.wrap_t != TextureWrapMode::clamp_to_edge;
  const bool limited_npot = npot && !caps.has(extension_texture_npot);
  const bool too_big = d.width > caps.limits.texture_size || d.height > caps.limits.texture_size;
  if (limited_npot && !repeats) mipmaps = false;  // ES 2.0 samples a clamped NPOT texture without mipmaps

  GpuTexture gpu;
  glGenTextures(1, &gpu.texture);
  glBindTexture(GL_TEXTURE_2D, gpu.texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gpu.width = d.width;
  gpu.height = d.height;
  if (too_big || (limited_npot && repeats)) {
    std::vector<std::uint8_t> rgba = shrink_to_fit(to_rgba8(t), gpu.width, gpu.height, caps.limits.texture_size);
    if (limited_npot && repeats) {
      const std::uint32_t w = std::min(next_power_of_two(gpu.width), caps.limits.texture_size);
      const std::uint32_t h = std::min(next_power_of_two(gpu.height), caps.limits.texture_size);
      rgba = resample_rgba8(rgba, gpu.width, gpu.height, w, h);
      gpu.width = w;
      gpu.height = h;
    }
    gpu.resized = true;
    gpu.bytes = upload_levels(TextureFormat::rgba8, rgba.data(), gpu.width, gpu.height, mipmaps);
  } else {
    gpu.bytes = upload_levels(d.format, t.pixels.data(), d.width, d.height, mipmaps);
  }
  const float anisotropy =
      caps.has(extension_texture_filter_anisotropic) ? std::min(max_anisotropy, caps.max_anisotropy) : 1.0f;
  set_sampler(d, mipmaps, anisotropy);
  glBindTexture(GL_TEXTURE_2D, 0);
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    release(gpu);
    return make_error(error == GL_OUT_OF_MEMORY ? ErrorCode::out_of_memory : ErrorCode::device_unavailable,
                      "gles2: uploading texture '" + t.label + "' failed (GL error " + std::to_string(error) + ")");
  }
  return gpu;
}

void release(GpuTexture& texture) {
  if (texture.texture) glDeleteTextures(1, &texture.texture);
  texture = GpuTexture{};
}

Status update_texels(TextureData& t, const GpuTexture& gpu, const TextureUpdateDesc& u) {
  if (gpu.resized)
    return make_error(ErrorCode::unsupported, "gles2: texture '" + t.label +
                                                  "' was resized at upload (a repeating non-power-of-two size "
                                                  "without OES_texture_npot, or over the driver's limit): no update");
  const std::size_t texel = texel_bytes(t.desc.format), row = std::size_t(u.width) * texel;
  const auto* from = static_cast<const std::uint8_t*>(u.pixels);
  for (std::uint32_t y = 0; y < u.height && !t.pixels.empty(); ++y)
    std::memcpy(&t.pixels[((std::size_t(u.y) + y) * t.desc.width + u.x) * texel], from + y * row, row);
  if (!gpu.texture) return {};
  const GlFormat f = gl_format(t.desc.format);
  glBindTexture(GL_TEXTURE_2D, gpu.texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, GLint(u.x), GLint(u.y), GLsizei(u.width), GLsizei(u.height), f.format, f.type,
                  u.pixels);
  glBindTexture(GL_TEXTURE_2D, 0);
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return {};
  return make_error(ErrorCode::device_unavailable,
                    "gles2: updating texture '" + t.label + "' failed (GL error " + std::to_string(error) + ")");
}

}  // namespace facet::gles2
