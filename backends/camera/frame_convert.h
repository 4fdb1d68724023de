// A captured frame's Y'CbCr to a texture's texels, on the CPU, by facet's rule
// (ycbcr_rule.h): the layouts a V4L2 camera delivers (YUYV, NV12) and the one
// the MJPEG decoder leaves (Y'CbCr 4:4:4 interleaved), to RGBA8 (alpha 255) or
// RGB565 (native-endian, each channel's top bits, as runtime/backend's pack565).
// Chroma is taken as it is sited in the frame, without interpolation: a pair of
// pixels shares its Cb and Cr (YUYV), a 2x2 block does (NV12).
#pragma once

#include <cstddef>
#include <cstdint>

#include "backends/camera/ycbcr_rule.h"
#include "runtime/backend/backend_types.h"
#include "runtime/core/error.h"

namespace facet::camera {

enum class FrameLayout : std::uint8_t {
  yuyv = 0,  // V4L2_PIX_FMT_YUYV: Y0 Cb Y1 Cr for each pair of pixels
  nv12,      // V4L2_PIX_FMT_NV12: the Y plane, then Cb Cr pairs for each 2x2 block, at the same stride
  ycbcr444,  // Y Cb Cr for each pixel (libjpeg's JCS_YCbCr output)
};

// A frame as the driver or the decoder left it.
struct FrameView {
  const std::uint8_t* bytes = nullptr;
  std::size_t size = 0;  // bytes filled (the buffer's bytesused)
  std::uint32_t width = 0, height = 0;
  std::uint32_t bytes_per_line = 0;  // of the (first) plane, as VIDIOC_S_FMT returned it
  FrameLayout layout = FrameLayout::yuyv;
};

// Bytes a frame of this view's layout, size and stride takes; 0 where they do
// not fit together (a stride shorter than a row, an odd width of YUYV or NV12,
// an odd height of NV12, a zero size).
std::size_t frame_bytes(const FrameView& frame);

// Writes width x height texels of `format` (rgba8 or rgb565), rows tight, to
// `out`. invalid_argument, saying which, when frame_bytes is 0 or more than
// frame.size (a short frame), or for a format that is neither.
Status convert_frame(const FrameView& frame, const YcbcrRule& rule, TextureFormat format, void* out);

}  // namespace facet::camera
