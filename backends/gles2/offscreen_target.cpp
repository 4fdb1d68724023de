#include "backends/gles2/offscreen_target.h"

#include <GLES2/gl2ext.h>

#include <string>

#include "runtime/backend/pixel_codec.h"
#include "runtime/backend/pixel_format.h"

namespace facet::gles2 {

Status OffscreenTarget::prepare(std::int32_t width, std::int32_t height, bool depth24) {
  if (framebuffer_ && width == width_ && height == height_ && depth24 == depth24_) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    return {};
  }
  release(true);
  width_ = width;
  height_ = height;
  depth24_ = depth24;
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  // A texture, not a renderbuffer, so that upload() can write it.
  glGenTextures(1, &color_);
  glBindTexture(GL_TEXTURE_2D, color_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, depth24 ? GL_DEPTH_COMPONENT24_OES : GL_DEPTH_COMPONENT16, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release(true);
    return make_error(ErrorCode::device_unavailable,
                      "gles2: the " + std::to_string(width) + "x" + std::to_string(height) +
                          " RGBA8 framebuffer is incomplete (status " + std::to_string(status) + ")");
  }
  return {};
}

void OffscreenTarget::upload(const RenderTarget& target, const Rect& region) {
  if (region.empty()) return;
  const ColorSurface& s = target.color;
  const std::int32_t stride = s.stride_bytes ? s.stride_bytes : s.width * bytes_per_pixel(s.format);
  rows_.resize(std::size_t(region.width) * region.height * 4);
  colors_.resize(std::size_t(region.width));
  for (std::int32_t y = 0; y < region.height; ++y) {
    const auto* row = static_cast<const std::uint8_t*>(s.pixels) + std::size_t(region.y + y) * stride +
                      std::size_t(region.x) * bytes_per_pixel(s.format);
    decode_row(s.format, row, region.width, colors_.data());
    std::uint8_t* out = &rows_[std::size_t(y) * region.width * 4];
    for (std::int32_t x = 0; x < region.width; ++x) {
      const Rgba8 c = colors_[std::size_t(x)];
      out[4 * x] = c.r;
      out[4 * x + 1] = c.g;
      out[4 * x + 2] = c.b;
      out[4 * x + 3] = c.a;
    }
  }
  glBindTexture(GL_TEXTURE_2D, color_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, region.x, region.y, region.width, region.height, GL_RGBA, GL_UNSIGNED_BYTE,
                  rows_.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

void OffscreenTarget::read_back(const RenderTarget& target, const Rect& region, std::int32_t k, const Rgba8* clear) {
  if (region.empty()) return;
  const ColorSurface& s = target.color;
  const std::int32_t w = region.width * k, h = region.height * k;
  rows_.resize(std::size_t(w) * h * 4);
  colors_.resize(std::size_t(region.width));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(region.x * k, region.y * k, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows_.data());
  const std::int32_t stride = s.stride_bytes ? s.stride_bytes : s.width * bytes_per_pixel(s.format);
  const bool dither = target.dither && bytes_per_pixel(s.format) == 2;
  const std::uint32_t samples = std::uint32_t(k * k);
  // Anti-aliased frames dither every pixel, the clear colour too (sample_resolve).
  const bool keep_background = dither && k == 1;
  before_.resize(keep_background && !clear ? std::size_t(region.width) : 0);
  for (std::int32_t y = 0; y < region.height; ++y) {
    auto* out = static_cast<std::uint8_t*>(s.pixels) + std::size_t(region.y + y) * stride +
                std::size_t(region.x) * bytes_per_pixel(s.format);
    if (!before_.empty()) decode_row(s.format, out, region.width, before_.data());
    for (std::int32_t x = 0; x < region.width; ++x) {
      std::uint32_t sum[4] = {0, 0, 0, 0};
      for (std::int32_t sy = 0; sy < k; ++sy) {
        const std::uint8_t* row = &rows_[std::size_t(y * k + sy) * w * 4];
        for (std::int32_t sx = 0; sx < k; ++sx)
          for (int c = 0; c < 4; ++c) sum[c] += row[std::size_t(x * k + sx) * 4 + c];
      }
      Rgba8 c{std::uint8_t((sum[0] + samples / 2) / samples), std::uint8_t((sum[1] + samples / 2) / samples),
              std::uint8_t((sum[2] + samples / 2) / samples), std::uint8_t((sum[3] + samples / 2) / samples)};
      const bool background = keep_background && c == (clear ? *clear : before_[std::size_t(x)]);
      if (dither && !background)
        c = pixel_codec::dither_565(c, region.x + x + target.origin_x, region.y + y + target.origin_y);
      colors_[std::size_t(x)] = c;
    }
    encode_row(s.format, colors_.data(), region.width, out);
  }
}

void OffscreenTarget::release(bool context_alive) {
  if (context_alive && framebuffer_) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
  }
  framebuffer_ = color_ = depth_ = 0;
  width_ = height_ = 0;
}

std::size_t OffscreenTarget::gpu_bytes() const { return std::size_t(width_) * height_ * (4 + (depth24_ ? 4 : 2)); }

}  // namespace facet::gles2
