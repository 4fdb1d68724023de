// Pixel formats of render targets, named and numbered as DRM fourcc codes
// (drm_fourcc.h), so a target can be a DRM dumb buffer or an fbdev mapping as is.
// DRM formats are little-endian: XRGB8888 is the bytes B, G, R, X in memory.
// Colour is straight (not premultiplied) alpha everywhere in facet.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace facet {

constexpr std::uint32_t fourcc(char a, char b, char c, char d) {
  return std::uint32_t(std::uint8_t(a)) | std::uint32_t(std::uint8_t(b)) << 8 | std::uint32_t(std::uint8_t(c)) << 16 |
         std::uint32_t(std::uint8_t(d)) << 24;
}
constexpr std::uint32_t drm_format_big_endian = 1u << 31;  // DRM_FORMAT_BIG_ENDIAN

enum class PixelFormat : std::uint32_t {
  undefined = 0,
  argb8888 = fourcc('A', 'R', '2', '4'),  // bytes B G R A
  xrgb8888 = fourcc('X', 'R', '2', '4'),  // bytes B G R 0xFF
  abgr8888 = fourcc('A', 'B', '2', '4'),  // bytes R G B A
  rgb565 = fourcc('R', 'G', '1', '6'),    // u16 little-endian, R in bits 15..11
  bgr565 = fourcc('B', 'G', '1', '6'),    // u16 little-endian, B in bits 15..11
  // RGB565 with the two bytes swapped (big-endian u16), as most SPI panels take it.
  rgb565_be = fourcc('R', 'G', '1', '6') | drm_format_big_endian,
};

// One pixel as 8-bit straight RGBA; the currency between shading and encoding.
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

int bytes_per_pixel(PixelFormat format);
bool has_alpha(PixelFormat format);
// "XRGB8888", "RGB565", "RGB565_BE", ...; nullptr for an unknown value.
const char* pixel_format_name(PixelFormat format);
// Case-insensitive inverse of pixel_format_name.
std::optional<PixelFormat> parse_pixel_format(std::string_view name);

// Encodes one pixel at p. Formats without alpha drop it (XRGB8888 writes X = 0xFF).
// 565 formats truncate to 5/6 bits; the soft backend adds dither before this.
void encode_pixel(PixelFormat format, Rgba8 color, void* p);
// Decodes one pixel; 565 is expanded by bit replication (0x1F -> 0xFF), alpha of
// formats without alpha reads as 0xFF.
Rgba8 decode_pixel(PixelFormat format, const void* p);

// The 4x4 ordered dither of 565 targets is pixel_codec::dither_565 (pixel_codec.h).

// Span helpers: one switch on the format per call, not per pixel. The inline
// per-pixel codecs for a rasterizer's own loops are in pixel_codec.h.
// Writes count copies of color at row, undithered (clears store the value as given).
void fill_row(PixelFormat format, void* row, std::int32_t count, Rgba8 color);
// Encodes count colours from colors into row, truncating as encode_pixel does.
void encode_row(PixelFormat format, const Rgba8* colors, std::int32_t count, void* row);
// Decodes count pixels from row into colors.
void decode_row(PixelFormat format, const void* row, std::int32_t count, Rgba8* colors);

}  // namespace facet
