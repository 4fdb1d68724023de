// MJPEG frames (each a JPEG image, as UVC cameras send them) decoded with
// libjpeg-turbo to Y'CbCr 4:4:4, not to RGB: libjpeg's integer inverse DCT
// (JDCT_ISLOW) and out_color_space JCS_YCbCr leave facet's own rule
// (ycbcr_rule.h, full range as JFIF says) to make the RGB, so the bytes are the
// same on every CPU whatever SIMD libjpeg-turbo picks. The chroma upsampling is
// libjpeg's "fancy" one, in integers too. A frame without Huffman tables (many
// cameras leave them out) decodes with the standard ones, which libjpeg-turbo
// supplies. Built with FACET_WITH_JPEG.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "runtime/core/error.h"

namespace facet::camera {

class MjpegDecoder {
 public:
  MjpegDecoder();
  ~MjpegDecoder();
  MjpegDecoder(const MjpegDecoder&) = delete;
  MjpegDecoder& operator=(const MjpegDecoder&) = delete;

  // Decodes one JPEG image of `size` bytes, which must be width x height with 3
  // components (Y'CbCr), into `ycbcr` (width * height * 3 bytes: Y Cb Cr a
  // pixel, rows tight). bad_format, with libjpeg's message, for a frame
  // that is not such a JPEG (truncated, corrupt, another size, greyscale);
  // nothing is read past `size`. libjpeg allocates its per-image working memory
  // inside each decode (its image pool), and frees it before returning.
  Status decode(const std::uint8_t* data, std::size_t size, std::uint32_t width, std::uint32_t height,
                std::uint8_t* ycbcr);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace facet::camera
