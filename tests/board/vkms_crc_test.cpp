// The CRC the DRM tests expect from vkms (vkms_crc.h), checked without a
// device: Linux's crc32_le against the standard CRC-32 check value, and a
// frame's CRC against its rows' bytes laid out as vkms lays them out.
#include "tests/board/vkms_crc.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string_view>

namespace facet::board {
namespace {

TEST(VkmsCrc, Crc32LeIsZlibsCrc32WithoutTheInversions) {
  constexpr std::string_view check = "123456789";
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(check.data()), check.size());
  // CRC-32's check value (zlib's crc32("123456789")) is 0xcbf43926.
  EXPECT_EQ(crc32_le(0xffffffffu, bytes) ^ 0xffffffffu, 0xcbf43926u);
  EXPECT_EQ(crc32_le(0, {}), 0u);
}

TEST(VkmsCrc, FrameIsComposedAsSixteenBitArgbRowByRow) {
  // Two rows of one pixel each, in a buffer two pixels wide (the pitch).
  const std::array<std::uint32_t, 4> pixels = {0x00123456u, 0xdeadbeefu, 0xff0080ffu, 0u};
  const std::array<std::uint8_t, 8> first = {0xff, 0xff, 0x12, 0x12, 0x34, 0x34, 0x56, 0x56};
  const std::array<std::uint8_t, 8> second = {0xff, 0xff, 0x00, 0x00, 0x80, 0x80, 0xff, 0xff};
  EXPECT_EQ(vkms_frame_crc_xrgb8888(pixels, 1, 2, 2), crc32_le(crc32_le(0, first), second));
}

}  // namespace
}  // namespace facet::board
