// The GPU pass that takes a frame drawn into the offscreen framebuffer (k x k
// samples a pixel, row 0 the image's top) to the screen: a quad over the
// frame's region in the default framebuffer, turned as screen_turn.h turns
// the screen's frames, each pixel the rounded mean of its k x k stored samples
// (as offscreen_target.cpp resolves on the CPU) and, for 565 targets,
// truncated to 5, 6 and 5 bits as the software backend encodes them, after
// its ordered dither where the target dithers (pixel_codec::dither_565: the
// 4x4 Bayer threshold of its logical pixel). As there, the clear colour of a
// frame without anti-aliasing is not dithered.
// ES 2.0 has no framebuffer blit, so the pass is a draw: one program per k
// and dither, built on first use.
#pragma once

#include <GLES2/gl2.h>

#include <array>
#include <cstdint>

#include "backends/gles2/gl_state.h"
#include "runtime/backend/rotation.h"
#include "runtime/backend/target.h"
#include "runtime/core/error.h"

namespace facet::gles2 {

struct ScreenResolveDesc {
  GLuint image = 0;                                // the offscreen framebuffer's colour texture
  std::int32_t image_width = 0, image_height = 0;  // its size, samples
  std::int32_t k = 1;                              // samples a pixel, each way: 1, 2 or 4
  std::int32_t width = 0, height = 0;              // the logical image
  Rotation rotation = Rotation::none;
  Rect region;                        // the logical pixels to write
  bool format565 = false;             // truncated to 5-6-5 bits, as a 565 target is encoded
  bool dither565 = false;             // and dithered first (format565 only)
  bool screen565 = false;             // the default framebuffer holds 5-6-5 bits (else 8-bit channels)
  const Rgba8* background = nullptr;  // the colour left undithered, nullptr: none
  bool highp = true;                  // highp fragment shaders (GL_FRAGMENT_PRECISION_HIGH)
};

class ScreenResolve {
 public:
  // Draws the pass into framebuffer 0; `gl`'s cache is reset after it.
  // unsupported, with the driver's log, where its program does not build.
  Status draw(const ScreenResolveDesc& desc, GlState& gl);
  // Deletes the programs and the quad (context alive), or forgets them.
  void release(bool context_alive);
  std::uint32_t programs_built() const { return built_; }

 private:
  struct Program {
    GLuint program = 0;
    GLint image = -1, texel = -1, region = -1, image_size = -1, turn = -1, background = -1;
  };
  Result<Program*> program_for(const ScreenResolveDesc& desc);

  // By k (1, 2, 4) and format (8-bit, 565, 565 dithered): 3 x 3; the 565
  // screen and precision are the context's, fixed for its life.
  std::array<Program, 9> programs_{};
  GLuint quad_ = 0;
  std::uint32_t built_ = 0;
};

}  // namespace facet::gles2
