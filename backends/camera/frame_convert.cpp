// Y'CbCr frames to RGBA8 or RGB565 texels, row by row (frame_convert.h).
#include "backends/camera/frame_convert.h"

#include <cstring>
#include <string>

#include "runtime/backend/pixel_codec.h"

namespace facet::camera {
namespace {

// Where a converted pixel goes: 4 bytes, or one native-endian uint16.
struct Rgba8Out {
  static constexpr std::size_t bytes = 4;
  static void put(std::uint8_t* p, Rgb8 c) {
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = 255;
  }
};
struct Rgb565Out {
  static constexpr std::size_t bytes = 2;
  static void put(std::uint8_t* p, Rgb8 c) {
    const std::uint16_t v = pixel_codec::pack565(c.r, c.g, c.b);
    std::memcpy(p, &v, 2);
  }
};

template <class Out>
void yuyv_row(const YcbcrRule& k, const std::uint8_t* in, std::uint32_t width, std::uint8_t* out) {
  for (std::uint32_t x = 0; x < width; x += 2, in += 4, out += 2 * Out::bytes) {
    Out::put(out, to_rgb8(k, in[0], in[1], in[3]));
    Out::put(out + Out::bytes, to_rgb8(k, in[2], in[1], in[3]));
  }
}

template <class Out>
void nv12_row(const YcbcrRule& k, const std::uint8_t* luma, const std::uint8_t* chroma, std::uint32_t width,
              std::uint8_t* out) {
  for (std::uint32_t x = 0; x < width; x += 2, luma += 2, chroma += 2, out += 2 * Out::bytes) {
    Out::put(out, to_rgb8(k, luma[0], chroma[0], chroma[1]));
    Out::put(out + Out::bytes, to_rgb8(k, luma[1], chroma[0], chroma[1]));
  }
}

template <class Out>
void ycbcr444_row(const YcbcrRule& k, const std::uint8_t* in, std::uint32_t width, std::uint8_t* out) {
  for (std::uint32_t x = 0; x < width; ++x, in += 3, out += Out::bytes) Out::put(out, to_rgb8(k, in[0], in[1], in[2]));
}

template <class Out>
void convert(const FrameView& f, const YcbcrRule& k, std::uint8_t* out) {
  const std::size_t out_row = std::size_t(f.width) * Out::bytes;
  const std::uint8_t* chroma_plane = f.bytes + std::size_t(f.bytes_per_line) * f.height;
  for (std::uint32_t y = 0; y < f.height; ++y, out += out_row) {
    const std::uint8_t* row = f.bytes + std::size_t(y) * f.bytes_per_line;
    switch (f.layout) {
      case FrameLayout::yuyv: yuyv_row<Out>(k, row, f.width, out); break;
      case FrameLayout::nv12:
        nv12_row<Out>(k, row, chroma_plane + std::size_t(y / 2) * f.bytes_per_line, f.width, out);
        break;
      case FrameLayout::ycbcr444: ycbcr444_row<Out>(k, row, f.width, out); break;
    }
  }
}

}  // namespace

std::size_t frame_bytes(const FrameView& f) {
  if (f.width == 0 || f.height == 0) return 0;
  const std::size_t stride = f.bytes_per_line, rows = f.height;
  switch (f.layout) {
    case FrameLayout::yuyv:
      if (f.width % 2 != 0 || stride < std::size_t(f.width) * 2) return 0;
      return stride * rows;
    case FrameLayout::nv12:
      if (f.width % 2 != 0 || f.height % 2 != 0 || stride < f.width) return 0;
      return stride * rows * 3 / 2;
    case FrameLayout::ycbcr444:
      if (stride < std::size_t(f.width) * 3) return 0;
      return stride * rows;
  }
  return 0;
}

Status convert_frame(const FrameView& frame, const YcbcrRule& rule, TextureFormat format, void* out) {
  const std::size_t needed = frame_bytes(frame);
  if (needed == 0)
    return make_error(ErrorCode::invalid_argument,
                      "camera frame: " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + " with " +
                          std::to_string(frame.bytes_per_line) + " bytes a line does not fit its pixel layout");
  if (!frame.bytes || frame.size < needed)
    return make_error(ErrorCode::invalid_argument, "camera frame: " + std::to_string(frame.size) +
                                                       " bytes, short of the " + std::to_string(needed) +
                                                       " its size and layout take");
  auto* texels = static_cast<std::uint8_t*>(out);
  if (format == TextureFormat::rgba8) {
    convert<Rgba8Out>(frame, rule, texels);
  } else if (format == TextureFormat::rgb565) {
    convert<Rgb565Out>(frame, rule, texels);
  } else {
    return make_error(ErrorCode::invalid_argument, "camera frame: converts to rgba8 or rgb565 textures only");
  }
  return {};
}

}  // namespace facet::camera
