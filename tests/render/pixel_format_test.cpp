// Pixel formats: names, sizes, the byte layout of each format in memory, exact
// encode/decode round trips, 565 bit replication, dither thresholds, span helpers.
#include "runtime/backend/pixel_format.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "runtime/backend/pixel_codec.h"
#include "tests/render/test_printers.h"

namespace facet {
namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr std::array<PixelFormat, 6> all_formats = {PixelFormat::argb8888, PixelFormat::xrgb8888,
                                                    PixelFormat::abgr8888, PixelFormat::rgb565,
                                                    PixelFormat::bgr565,   PixelFormat::rgb565_be};
constexpr std::array<PixelFormat, 3> formats_8888 = {PixelFormat::argb8888, PixelFormat::xrgb8888,
                                                     PixelFormat::abgr8888};
constexpr std::array<PixelFormat, 3> formats_565 = {PixelFormat::rgb565, PixelFormat::bgr565, PixelFormat::rgb565_be};

Bytes encoded(PixelFormat format, Rgba8 color) {
  Bytes bytes(std::size_t(bytes_per_pixel(format)), 0xAA);
  encode_pixel(format, color, bytes.data());
  return bytes;
}

// The 16-bit value of a 565 pixel, whatever its byte order.
std::uint16_t raw565(PixelFormat format, const Bytes& bytes) {
  return format == PixelFormat::rgb565_be ? std::uint16_t(bytes[0] << 8 | bytes[1])
                                          : std::uint16_t(bytes[0] | bytes[1] << 8);
}

Bytes bytes_of565(PixelFormat format, std::uint16_t raw) {
  return format == PixelFormat::rgb565_be ? Bytes{std::uint8_t(raw >> 8), std::uint8_t(raw)}
                                          : Bytes{std::uint8_t(raw), std::uint8_t(raw >> 8)};
}

TEST(PixelFormat, NamesParseBackCaseInsensitively) {
  for (PixelFormat format : all_formats) {
    const char* name = pixel_format_name(format);
    ASSERT_NE(name, nullptr);
    EXPECT_EQ(parse_pixel_format(name), format) << name;
    std::string lower(name);
    for (char& c : lower) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    EXPECT_EQ(parse_pixel_format(lower), format) << lower;
  }
  EXPECT_STREQ(pixel_format_name(PixelFormat::rgb565_be), "RGB565_BE");
  EXPECT_EQ(parse_pixel_format("Xrgb8888"), PixelFormat::xrgb8888);
  EXPECT_EQ(parse_pixel_format("RGB888"), std::nullopt);
  EXPECT_EQ(parse_pixel_format("RGB565_"), std::nullopt);
  EXPECT_EQ(parse_pixel_format(""), std::nullopt);
  EXPECT_EQ(pixel_format_name(PixelFormat::undefined), nullptr);
}

TEST(PixelFormat, SizesAndAlpha) {
  EXPECT_EQ(bytes_per_pixel(PixelFormat::argb8888), 4);
  EXPECT_EQ(bytes_per_pixel(PixelFormat::xrgb8888), 4);
  EXPECT_EQ(bytes_per_pixel(PixelFormat::abgr8888), 4);
  EXPECT_EQ(bytes_per_pixel(PixelFormat::rgb565), 2);
  EXPECT_EQ(bytes_per_pixel(PixelFormat::bgr565), 2);
  EXPECT_EQ(bytes_per_pixel(PixelFormat::rgb565_be), 2);
  EXPECT_EQ(bytes_per_pixel(PixelFormat::undefined), 0);
  EXPECT_TRUE(has_alpha(PixelFormat::argb8888));
  EXPECT_TRUE(has_alpha(PixelFormat::abgr8888));
  EXPECT_FALSE(has_alpha(PixelFormat::xrgb8888));
  EXPECT_FALSE(has_alpha(PixelFormat::rgb565));
  EXPECT_FALSE(has_alpha(PixelFormat::undefined));
  for (PixelFormat format : all_formats)
    pixel_codec::with_pixel_codec(format, [&](auto codec) { EXPECT_EQ(codec.bytes, bytes_per_pixel(format)); });
}

TEST(PixelFormat, ByteOrderOfRedInMemory) {
  const Rgba8 red = {0xFF, 0, 0, 0xFF};
  EXPECT_EQ(encoded(PixelFormat::xrgb8888, red), (Bytes{0x00, 0x00, 0xFF, 0xFF}));
  EXPECT_EQ(encoded(PixelFormat::argb8888, red), (Bytes{0x00, 0x00, 0xFF, 0xFF}));
  EXPECT_EQ(encoded(PixelFormat::abgr8888, red), (Bytes{0xFF, 0x00, 0x00, 0xFF}));
  EXPECT_EQ(encoded(PixelFormat::rgb565, red), (Bytes{0x00, 0xF8}));
  EXPECT_EQ(encoded(PixelFormat::bgr565, red), (Bytes{0x1F, 0x00}));
  EXPECT_EQ(encoded(PixelFormat::rgb565_be, red), (Bytes{0xF8, 0x00}));
}

TEST(PixelFormat, ByteOrderOfEveryChannel) {
  const Rgba8 c = {0x11, 0x22, 0x33, 0x44};
  EXPECT_EQ(encoded(PixelFormat::argb8888, c), (Bytes{0x33, 0x22, 0x11, 0x44}));
  EXPECT_EQ(encoded(PixelFormat::xrgb8888, c), (Bytes{0x33, 0x22, 0x11, 0xFF}));  // X is written as 0xFF
  EXPECT_EQ(encoded(PixelFormat::abgr8888, c), (Bytes{0x11, 0x22, 0x33, 0x44}));
  const Rgba8 green = {0, 0xFF, 0, 0}, blue = {0, 0, 0xFF, 0};
  EXPECT_EQ(encoded(PixelFormat::rgb565, green), (Bytes{0xE0, 0x07}));
  EXPECT_EQ(encoded(PixelFormat::rgb565_be, green), (Bytes{0x07, 0xE0}));
  EXPECT_EQ(encoded(PixelFormat::rgb565, blue), (Bytes{0x1F, 0x00}));
  EXPECT_EQ(encoded(PixelFormat::bgr565, blue), (Bytes{0x00, 0xF8}));
  EXPECT_EQ(encoded(PixelFormat::rgb565_be, blue), (Bytes{0x00, 0x1F}));
}

TEST(PixelFormat, FormatsWithoutAlphaDecodeItAsOpaque) {
  const Bytes xrgb = {0x01, 0x02, 0x03, 0x00};  // an X byte someone else wrote
  EXPECT_EQ(decode_pixel(PixelFormat::xrgb8888, xrgb.data()), (Rgba8{0x03, 0x02, 0x01, 0xFF}));
  for (PixelFormat format : formats_565)
    EXPECT_EQ(decode_pixel(format, encoded(format, {0, 0, 0, 0}).data()).a, 0xFF) << pixel_format_name(format);
}

TEST(PixelFormat, Formats8888RoundTripEveryValueOfEveryChannel) {
  for (PixelFormat format : formats_8888) {
    const bool alpha = has_alpha(format);
    for (int v = 0; v < 256; ++v) {
      const auto u = std::uint8_t(v);
      // Each channel takes every value while the others hold distinct ones.
      const std::array<Rgba8, 4> colors = {Rgba8{u, 0x5A, 0xA5, 0x3C}, Rgba8{0x5A, u, 0xA5, 0x3C},
                                           Rgba8{0x5A, 0xA5, u, 0x3C}, Rgba8{0x5A, 0xA5, 0x3C, u}};
      for (Rgba8 c : colors) {
        Rgba8 expected = c;
        if (!alpha) expected.a = 0xFF;
        ASSERT_EQ(decode_pixel(format, encoded(format, c).data()), expected) << pixel_format_name(format) << " " << v;
      }
    }
  }
}

TEST(PixelFormat, Formats565TruncateEveryValueAndRoundTripEveryCode) {
  for (PixelFormat format : formats_565) {
    const bool blue_high = format == PixelFormat::bgr565;
    for (int v = 0; v < 256; ++v) {
      const auto u = std::uint8_t(v);
      const std::uint16_t r = raw565(format, encoded(format, {u, 0, 0, 0xFF}));
      const std::uint16_t g = raw565(format, encoded(format, {0, u, 0, 0xFF}));
      const std::uint16_t b = raw565(format, encoded(format, {0, 0, u, 0xFF}));
      ASSERT_EQ(r, blue_high ? v >> 3 : (v >> 3) << 11) << pixel_format_name(format) << " " << v;
      ASSERT_EQ(g, (v >> 2) << 5) << pixel_format_name(format) << " " << v;
      ASSERT_EQ(b, blue_high ? (v >> 3) << 11 : v >> 3) << pixel_format_name(format) << " " << v;
    }
    // Every 16-bit code decodes to a colour that encodes back to the same code.
    for (std::uint32_t raw = 0; raw <= 0xFFFF; ++raw) {
      const Bytes bytes = bytes_of565(format, std::uint16_t(raw));
      ASSERT_EQ(encoded(format, decode_pixel(format, bytes.data())), bytes) << pixel_format_name(format) << " " << raw;
    }
  }
}

TEST(PixelFormat, Expands565ByBitReplication) {
  EXPECT_EQ(pixel_codec::expand5(0x1F), 0xFF);
  EXPECT_EQ(pixel_codec::expand5(0x10), 0x84);
  EXPECT_EQ(pixel_codec::expand5(0x00), 0x00);
  EXPECT_EQ(pixel_codec::expand6(0x3F), 0xFF);
  EXPECT_EQ(pixel_codec::expand6(0x20), 0x82);
  const Bytes white = {0xFF, 0xFF}, half_red = {0x00, 0x80}, half_green = {0x00, 0x04};
  EXPECT_EQ(decode_pixel(PixelFormat::rgb565, white.data()), (Rgba8{0xFF, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(decode_pixel(PixelFormat::rgb565, half_red.data()), (Rgba8{0x84, 0, 0, 0xFF}));
  EXPECT_EQ(decode_pixel(PixelFormat::rgb565, half_green.data()), (Rgba8{0, 0x82, 0, 0xFF}));
  EXPECT_EQ(decode_pixel(PixelFormat::bgr565, half_red.data()), (Rgba8{0, 0, 0x84, 0xFF}));
  const Bytes half_red_big_endian = {0x80, 0x00};
  EXPECT_EQ(decode_pixel(PixelFormat::rgb565_be, half_red_big_endian.data()), (Rgba8{0x84, 0, 0, 0xFF}));
  EXPECT_EQ(decode_pixel(PixelFormat::rgb565_be, half_red.data()), (Rgba8{0, 0x10, 0, 0xFF}));  // G = 000100
}

TEST(Dither565, IsTheIdentityAtTheOriginAndKeepsAlpha) {
  const Rgba8 c = {10, 20, 30, 40};
  EXPECT_EQ(pixel_codec::dither_565(c, 0, 0), c);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(pixel_codec::dither_565(c, x, y).a, 40);
  EXPECT_EQ(pixel_codec::dither_565(c, 1, 0), (Rgba8{14, 22, 34, 40}));  // Bayer value 8: +4 on 5-bit, +2 on 6-bit
  EXPECT_EQ(pixel_codec::dither_565(c, 0, 3), (Rgba8{17, 23, 37, 40}));  // Bayer value 15: +7, +3
}

TEST(Dither565, ThresholdsCoverOneStepEvenly) {
  std::array<int, 8> five_bit_count = {};
  std::array<int, 4> six_bit_count = {};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const Rgba8 d = pixel_codec::dither_565({0, 0, 0, 0}, x, y);
      ASSERT_LT(d.r, 8);
      ASSERT_LT(d.g, 4);
      ASSERT_EQ(d.r, d.b);
      ++five_bit_count[d.r];
      ++six_bit_count[d.g];
    }
  for (int n : five_bit_count) EXPECT_EQ(n, 2);
  for (int n : six_bit_count) EXPECT_EQ(n, 4);
}

TEST(Dither565, IsKeyedToCoordinatesModuloFour) {
  const Rgba8 c = {100, 100, 100, 255};
  for (int y = -4; y < 4; ++y)
    for (int x = -4; x < 4; ++x) {
      EXPECT_EQ(pixel_codec::dither_565(c, x, y), pixel_codec::dither_565(c, x & 3, y & 3)) << x << "," << y;
      EXPECT_EQ(pixel_codec::dither_565(c, x + 4000, y - 4000), pixel_codec::dither_565(c, x, y)) << x << "," << y;
    }
}

// Truncating the dithered value over a 4x4 block averages exactly to the input:
// the sum of 16 quantised codes is 16 * v / step.
TEST(Dither565, AveragesToTheInputOverABlock) {
  for (int v = 0; v <= 248; ++v) {
    int red_codes = 0, green_codes = 0;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        const Rgba8 d = pixel_codec::dither_565({std::uint8_t(v), std::uint8_t(v), 0, 0}, x, y);
        red_codes += d.r >> 3;
        green_codes += d.g >> 2;
      }
    ASSERT_EQ(red_codes, 2 * v) << v;
    ASSERT_EQ(green_codes, 4 * v) << v;
  }
}

TEST(Dither565, BlackAndWhiteStayBlackAndWhite) {
  for (PixelFormat format : formats_565)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        EXPECT_EQ(pixel_codec::dither_565({255, 255, 255, 255}, x, y), (Rgba8{255, 255, 255, 255}));
        EXPECT_EQ(raw565(format, encoded(format, pixel_codec::dither_565({0, 0, 0, 255}, x, y))), 0x0000);
        EXPECT_EQ(raw565(format, encoded(format, pixel_codec::dither_565({255, 255, 255, 255}, x, y))), 0xFFFF);
      }
}

TEST(PixelSpans, FillRowWritesTheUnditheredValueAndStopsAtCount) {
  const Rgba8 color = {0x07, 0x83, 0xFE, 0x40};
  for (PixelFormat format : all_formats) {
    const int bpp = bytes_per_pixel(format);
    Bytes row(std::size_t(6 * bpp), 0xAA);
    fill_row(format, row.data(), 5, color);
    const Bytes one = encoded(format, color);
    for (int i = 0; i < 5; ++i)
      EXPECT_EQ(Bytes(row.begin() + i * bpp, row.begin() + (i + 1) * bpp), one)
          << pixel_format_name(format) << " " << i;
    EXPECT_EQ(Bytes(row.begin() + 5 * bpp, row.end()), Bytes(std::size_t(bpp), 0xAA)) << pixel_format_name(format);
  }
}

TEST(PixelSpans, RowsMatchPixelByPixelCoding) {
  std::vector<Rgba8> colors;
  for (int i = 0; i < 7; ++i)
    colors.push_back({std::uint8_t(i * 37), std::uint8_t(255 - i * 29), std::uint8_t(i * i * 5), std::uint8_t(i * 40)});
  for (PixelFormat format : all_formats) {
    const int bpp = bytes_per_pixel(format);
    Bytes row(colors.size() * std::size_t(bpp));
    encode_row(format, colors.data(), std::int32_t(colors.size()), row.data());
    std::vector<Rgba8> decoded(colors.size());
    decode_row(format, row.data(), std::int32_t(colors.size()), decoded.data());
    for (std::size_t i = 0; i < colors.size(); ++i) {
      EXPECT_EQ(Bytes(row.begin() + std::ptrdiff_t(i) * bpp, row.begin() + std::ptrdiff_t(i + 1) * bpp),
                encoded(format, colors[i]))
          << pixel_format_name(format) << " " << i;
      EXPECT_EQ(decoded[i], decode_pixel(format, row.data() + i * std::size_t(bpp))) << pixel_format_name(format);
    }
  }
}

}  // namespace
}  // namespace facet
