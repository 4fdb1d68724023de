// The CRC of a frame as vkms computes it (vkms_crc.h).
#include "tests/board/vkms_crc.h"

#include <array>
#include <vector>

namespace facet::board {

namespace {

constexpr std::uint32_t kReflectedPolynomial = 0xedb88320u;

constexpr std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t byte = 0; byte < 256; ++byte) {
    std::uint32_t crc = byte;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc >> 1) ^ ((crc & 1u) != 0 ? kReflectedPolynomial : 0u);
    }
    table[byte] = crc;
  }
  return table;
}

constexpr auto kTable = crc_table();

// One pixel as struct pixel_argb_u16 in memory: a, r, g, b, each u16 little-endian.
void append_argb_u16(std::vector<std::uint8_t>& line, std::uint32_t xrgb) {
  const std::uint16_t channels[4] = {0xffff, static_cast<std::uint16_t>(((xrgb >> 16) & 0xffu) * 257u),
                                     static_cast<std::uint16_t>(((xrgb >> 8) & 0xffu) * 257u),
                                     static_cast<std::uint16_t>((xrgb & 0xffu) * 257u)};
  for (const std::uint16_t channel : channels) {
    line.push_back(static_cast<std::uint8_t>(channel & 0xffu));
    line.push_back(static_cast<std::uint8_t>(channel >> 8));
  }
}

}  // namespace

std::uint32_t crc32_le(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t byte : bytes) {
    crc = (crc >> 8) ^ kTable[(crc ^ byte) & 0xffu];
  }
  return crc;
}

std::uint32_t vkms_frame_crc_xrgb8888(std::span<const std::uint32_t> pixels, std::size_t width, std::size_t height,
                                      std::size_t pitch_pixels) {
  std::uint32_t crc = 0;
  std::vector<std::uint8_t> line;
  line.reserve(width * 8);
  for (std::size_t y = 0; y < height; ++y) {
    line.clear();
    for (std::size_t x = 0; x < width; ++x) {
      append_argb_u16(line, pixels[y * pitch_pixels + x]);
    }
    crc = crc32_le(crc, line);
  }
  return crc;
}

}  // namespace facet::board
