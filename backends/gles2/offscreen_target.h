// The framebuffer object a frame is drawn into (RGBA8 colour texture, 16- or
// 24-bit depth renderbuffer) and the way its pixels reach the caller's target:
// glReadPixels of the scissor's rows (GL's row 0 is the image's top row: the
// shaders draw the image y-down, shader_source.cpp), each anti-aliased pixel the rounded mean of its k x k samples,
// then dithered (565, keyed to logical pixels) and encoded into the target's format. As in the software backend, the
// clear colour is written undithered and pixels nothing was drawn on keep their bytes: a read-back pixel that is still
// the clear colour (or the target's pixel it was drawn over) is not dithered. (A drawn pixel of exactly that colour is
// then undithered too: at most one 565 step from the software backend's.) The read-back buffer is kept, so frames of
// one size allocate nothing.
#pragma once

#include <GLES2/gl2.h>

#include <cstdint>
#include <vector>

#include "runtime/backend/backend.h"
#include "runtime/core/error.h"

namespace facet::gles2 {

class OffscreenTarget {
 public:
  // (Re)makes the framebuffer when the size or depth changes; it is then bound.
  // device_unavailable where GL calls it incomplete.
  Status prepare(std::int32_t width, std::int32_t height, bool depth24);
  // Writes the target's pixels in `region` (surface coordinates) into the
  // colour texture, so that a frame drawn without a colour clear draws over them.
  void upload(const RenderTarget& target, const Rect& region);
  // Reads `region` (surface pixels; the framebuffer holds it k times over) back
  // into the target. `clear`: the colour the frame was cleared to, nullptr where
  // it drew over the target's pixels.
  void read_back(const RenderTarget& target, const Rect& region, std::int32_t k, const Rgba8* clear);
  // Forgets the GL names (a lost context took them) or deletes them.
  void release(bool context_alive);

  GLuint framebuffer() const { return framebuffer_; }
  GLuint color_texture() const { return color_; }
  std::int32_t width() const { return width_; }
  std::int32_t height() const { return height_; }
  std::size_t gpu_bytes() const;
  std::size_t cpu_bytes() const { return rows_.capacity() + (colors_.capacity() + before_.capacity()) * sizeof(Rgba8); }

 private:
  GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
  std::int32_t width_ = 0, height_ = 0;
  bool depth24_ = false;
  std::vector<std::uint8_t> rows_;  // read back, RGBA8
  std::vector<Rgba8> colors_;       // one resolved row
  std::vector<Rgba8> before_;       // the target's row as it was (dithered frames without a clear)
};

}  // namespace facet::gles2
