// Owned images: creation limits, the surface view, pixel access, format conversion.
#include "runtime/backend/image.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/render/test_printers.h"

namespace facet {
namespace {

TEST(Image, CreateGivesAZeroedTightlyPackedImage) {
  Result<Image> image = Image::create(13, 7, PixelFormat::rgb565);
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, 13);
  EXPECT_EQ(image->height, 7);
  EXPECT_EQ(image->format, PixelFormat::rgb565);
  EXPECT_EQ(image->stride_bytes, 26);
  EXPECT_EQ(image->pixels, std::vector<std::uint8_t>(26 * 7, 0));
  const ColorSurface surface = image->surface();
  EXPECT_EQ(surface.pixels, image->pixels.data());
  EXPECT_EQ(surface.stride_bytes, 26);
  EXPECT_EQ(surface.width, 13);
  EXPECT_EQ(surface.height, 7);
  EXPECT_EQ(surface.format, PixelFormat::rgb565);
}

TEST(Image, CreateRefusesWhatIsNotAnImage) {
  EXPECT_EQ(Image::create(0, 7, PixelFormat::abgr8888).code(), ErrorCode::invalid_argument);
  EXPECT_EQ(Image::create(7, -1, PixelFormat::abgr8888).code(), ErrorCode::invalid_argument);
  EXPECT_EQ(Image::create(7, 7, PixelFormat::undefined).code(), ErrorCode::unsupported);
  const Result<Image> huge = Image::create(max_image_size + 1, 1, PixelFormat::abgr8888);
  EXPECT_EQ(huge.code(), ErrorCode::out_of_range);
  EXPECT_NE(huge.error().message.find("16385x1"), std::string::npos) << huge.error().message;
  EXPECT_TRUE(Image::create(max_image_size, 1, PixelFormat::rgb565).ok());
}

TEST(Image, SetPixelWritesTheEncodedBytesAtItsPlace) {
  Image image = Image::create(3, 2, PixelFormat::xrgb8888).value();
  image.set_pixel(2, 1, {0x10, 0x20, 0x30, 0x00});
  const std::uint8_t* p = image.pixels.data() + 1 * 12 + 2 * 4;
  EXPECT_EQ(std::vector<std::uint8_t>(p, p + 4), (std::vector<std::uint8_t>{0x30, 0x20, 0x10, 0xFF}));
  EXPECT_EQ(image.pixel(2, 1), (Rgba8{0x10, 0x20, 0x30, 0xFF}));
  EXPECT_EQ(image.pixel(1, 1), (Rgba8{0, 0, 0, 0xFF}));
}

TEST(Image, SurfaceStrideResolvesZero) {
  ColorSurface surface{nullptr, 0, 5, 2, PixelFormat::bgr565};
  EXPECT_EQ(surface_stride(surface), 10);
  surface.stride_bytes = 16;
  EXPECT_EQ(surface_stride(surface), 16);
}

TEST(Image, ConvertDecodesAndReencodesEachPixelOfAPaddedSurface) {
  // A 3x2 ABGR8888 surface with 4 bytes of padding at the end of each row.
  std::vector<std::uint8_t> bytes = {
      0xFF, 0x00, 0x00, 0x80, 0x00, 0xFF, 0x00, 0xFF, 0x08, 0x04, 0xF8, 0x00, 0xEE, 0xEE, 0xEE, 0xEE,
      0x84, 0x82, 0x84, 0xFF, 0x00, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xEE, 0xEE, 0xEE, 0xEE,
  };
  const ColorSurface source{bytes.data(), 16, 3, 2, PixelFormat::abgr8888};
  const Image rgb565 = convert(source, PixelFormat::rgb565).value();
  EXPECT_EQ(rgb565.format, PixelFormat::rgb565);
  EXPECT_EQ(rgb565.stride_bytes, 6);
  EXPECT_EQ(rgb565.pixels, (std::vector<std::uint8_t>{0x00, 0xF8, 0xE0, 0x07, 0x3F, 0x08,  //
                                                      0x10, 0x84, 0x00, 0x00, 0xFF, 0xFF}));
  const Image argb = convert(source, PixelFormat::argb8888).value();
  EXPECT_EQ(argb.pixel(0, 0), (Rgba8{0xFF, 0x00, 0x00, 0x80}));
  EXPECT_EQ(argb.pixel(2, 0), (Rgba8{0x08, 0x04, 0xF8, 0x00}));
  EXPECT_EQ(argb.row(1)[0], 0x84);  // B first in memory
}

// A copy Image::create refuses comes back as its error, not an abort.
TEST(Image, ConvertReturnsWhatCreateRefuses) {
  std::uint8_t byte = 0;
  const ColorSurface too_wide{&byte, 4, max_image_size + 1, 1, PixelFormat::xrgb8888};
  const Result<Image> converted = convert(too_wide, PixelFormat::rgb565);
  ASSERT_FALSE(converted.ok());
  EXPECT_EQ(converted.code(), ErrorCode::out_of_range);
}

}  // namespace
}  // namespace facet
