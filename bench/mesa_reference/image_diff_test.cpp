#include "bench/mesa_reference/image_diff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace facet::mesa_reference {
namespace {

Image filled(std::int32_t width, std::int32_t height, PixelFormat format, Rgba8 color) {
  Image image = *Image::create(width, height, format);
  for (std::int32_t y = 0; y < height; ++y)
    for (std::int32_t x = 0; x < width; ++x) image.set_pixel(x, y, color);
  return image;
}

// 2x2, each pixel off in one channel: r by 25 (over 24), g by 24 (not over), b by 3.
Image shifted_copy() {
  Image b = filled(2, 2, PixelFormat::abgr8888, {10, 20, 30, 255});
  b.set_pixel(1, 0, {35, 20, 30, 255});
  b.set_pixel(0, 1, {10, 44, 30, 255});
  b.set_pixel(1, 1, {10, 20, 27, 255});
  return b;
}

TEST(ImageDiff, CountsPixelsOffByMoreThanTheThreshold) {
  const Image a = filled(2, 2, PixelFormat::abgr8888, {10, 20, 30, 255});
  const Result<ImageDiff> diff = diff_images(a, shifted_copy(), 24);
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->pixels, 4u);
  EXPECT_EQ(diff->pixels_off, 1u);
  EXPECT_DOUBLE_EQ(diff->off_percent(), 25.0);
  EXPECT_DOUBLE_EQ(diff->mean_abs[0], 25.0 / 4);
  EXPECT_DOUBLE_EQ(diff->mean_abs[1], 24.0 / 4);
  EXPECT_DOUBLE_EQ(diff->mean_abs[2], 3.0 / 4);
  EXPECT_EQ(diff->max_diff, 25);
}

TEST(ImageDiff, AThresholdOfTheLargestDifferenceCountsNone) {
  const Image a = filled(2, 2, PixelFormat::abgr8888, {10, 20, 30, 255});
  const Result<ImageDiff> diff = diff_images(a, shifted_copy(), 25);
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->pixels_off, 0u);
  EXPECT_EQ(diff->max_diff, 25);
}

TEST(ImageDiff, ComparesDecodedColoursAcrossFormatsAndIgnoresAlpha) {
  const Image xrgb = filled(3, 1, PixelFormat::xrgb8888, {200, 100, 50, 255});
  const Image abgr = filled(3, 1, PixelFormat::abgr8888, {200, 100, 50, 0});
  const Result<ImageDiff> diff = diff_images(xrgb, abgr, 0);
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->pixels_off, 0u);
  EXPECT_EQ(diff->max_diff, 0);
}

// 4x2 pixels, the green channel of 3 of them off by 10: the squared error is
// 3 * 10^2 over 8 * 3 channel values, so MSE = 300 / 24 and PSNR = 10 log10(255^2 / MSE).
TEST(ImageDiff, PsnrIsOverEveryColourChannelOfEveryPixel) {
  const Image a = filled(4, 2, PixelFormat::xrgb8888, {100, 100, 100, 255});
  Image b = filled(4, 2, PixelFormat::xrgb8888, {100, 100, 100, 255});
  for (std::int32_t x = 0; x < 3; ++x) b.set_pixel(x, 1, {100, 110, 100, 255});
  const Result<ImageDiff> diff = diff_images(a, b, 24);
  ASSERT_TRUE(diff.ok());
  const double mse = 3.0 * 10 * 10 / (8 * 3);
  EXPECT_NEAR(diff->psnr_db, 10.0 * std::log10(255.0 * 255.0 / mse), 1e-9);
  EXPECT_NEAR(diff->psnr_db, 37.1617, 1e-4);  // the same worked out by hand, against a slip in both
}

// Alpha is not a colour channel: pictures differing only there are identical.
TEST(ImageDiff, IdenticalColoursHaveInfinitePsnr) {
  const Image a = filled(3, 3, PixelFormat::abgr8888, {1, 2, 3, 0});
  const Image b = filled(3, 3, PixelFormat::abgr8888, {1, 2, 3, 255});
  const Result<ImageDiff> diff = diff_images(a, b, 0);
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->psnr_db, std::numeric_limits<double>::infinity());
}

// Every channel at its opposite extreme: MSE = 255^2, PSNR 0 dB.
TEST(ImageDiff, OppositePicturesHaveZeroPsnr) {
  const Image a = filled(2, 1, PixelFormat::rgb565, {0, 0, 0, 255});
  const Image b = filled(2, 1, PixelFormat::xrgb8888, {255, 255, 255, 255});
  const Result<ImageDiff> diff = diff_images(a, b, 24);
  ASSERT_TRUE(diff.ok());
  EXPECT_DOUBLE_EQ(diff->psnr_db, 0.0);
}

TEST(ImageDiff, RefusesImagesOfDifferentSizes) {
  const Image a = filled(2, 2, PixelFormat::abgr8888, {0, 0, 0, 255});
  const Image b = filled(2, 3, PixelFormat::abgr8888, {0, 0, 0, 255});
  const Result<ImageDiff> diff = diff_images(a, b, 24);
  ASSERT_FALSE(diff.ok());
  EXPECT_EQ(diff.code(), ErrorCode::invalid_argument);
  EXPECT_NE(diff.error().message.find("2x2 and 2x3"), std::string::npos);
}

}  // namespace
}  // namespace facet::mesa_reference
