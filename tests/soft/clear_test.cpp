// Frame clears (soft_backend.cpp's begin_frame): the clear colour, encoded once
// and copied along each row in pieces, and the far depth fill exactly the
// scissored rectangle of both planes, at row lengths that cross the 1 KiB
// pieces and odd widths, in 2- and 4-byte formats; nothing outside changes.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "backends/soft/soft_backend.h"

namespace facet::test {
namespace {

struct ClearCase {
  PixelFormat format;
  int bytes;
  DepthFormat depth;
  int depth_bytes;
  std::int32_t width;
};

// Clears rectangle (3, 1) .. (width - 2, 3) of a (width + 2) x 5 surface whose
// rows carry 6 bytes of padding, then checks every byte of both planes.
void check_clear(const ClearCase& c, const std::uint8_t* encoded) {
  const std::int32_t w = c.width + 2, h = 5;
  const std::int32_t stride = w * c.bytes + 6, depth_stride = w * c.depth_bytes + 6;
  std::vector<std::uint8_t> color(std::size_t(stride) * h, 0xAB), depth(std::size_t(depth_stride) * h, 0x12);
  RenderTarget t;
  t.color = {color.data(), stride, w, h, c.format};
  t.depth = {depth.data(), depth_stride, c.depth};
  t.scissor = {3, 1, c.width - 4, 3};
  FrameDesc frame;
  frame.clear.color_value = {0x10, 0x80, 0xF0, 0x7F};
  soft::SoftBackend backend;
  ASSERT_TRUE(backend.begin_frame(t, frame).ok());
  ASSERT_TRUE(backend.end_frame().ok());
  for (std::int32_t y = 0; y < h; ++y) {
    const bool row_inside = y >= 1 && y < 4;
    for (std::int32_t x = 0; x < stride; ++x) {
      const bool inside = row_inside && x / c.bytes >= 3 && x / c.bytes < c.width - 1 && x < w * c.bytes;
      ASSERT_EQ(color[std::size_t(y) * stride + x], inside ? encoded[x % c.bytes] : 0xAB) << x << "," << y;
    }
    for (std::int32_t x = 0; x < depth_stride; ++x) {
      const bool inside =
          row_inside && x / c.depth_bytes >= 3 && x / c.depth_bytes < c.width - 1 && x < w * c.depth_bytes;
      ASSERT_EQ(depth[std::size_t(y) * depth_stride + x], inside ? 0xFF : 0x12) << x << "," << y;
    }
  }
}

TEST(Clear, Xrgb8888AcrossPiecesFillsTheScissorOnly) {
  // 700 px: 2784 bytes cleared per row, two whole 1 KiB pieces and a part one.
  const std::uint8_t xrgb[4] = {0xF0, 0x80, 0x10, 0xFF};  // B G R X, little endian; X is written opaque
  check_clear({PixelFormat::xrgb8888, 4, DepthFormat::d32, 4, 700}, xrgb);
}

TEST(Clear, Rgb565OddWidthFillsTheScissorOnly) {
  // 1001 px: 1994 bytes of colour (one piece and a part), d16 depth alike.
  // 0x10 0x80 0xF0 -> r 2, g 32, b 30: (2 << 11) | (32 << 5) | 30 = 0x141E, little endian.
  const std::uint8_t rgb565[2] = {0x1E, 0x14};
  check_clear({PixelFormat::rgb565, 2, DepthFormat::d16, 2, 1001}, rgb565);
}

TEST(Clear, NarrowScissorOfOnePixel) {
  const std::uint8_t xrgb[4] = {0xF0, 0x80, 0x10, 0xFF};
  check_clear({PixelFormat::xrgb8888, 4, DepthFormat::d32, 4, 5}, xrgb);
}

}  // namespace
}  // namespace facet::test
