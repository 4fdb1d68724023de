// Framebuffer bit fields to facet formats, and the layouts refused with what they are.
#include "backends/display/fbdev/fb_format.h"

#include <gtest/gtest.h>

#include "tests/display/fbdev/fake_fb_device.h"

namespace facet::fbdev {
namespace {

struct Screen {
  fb_fix_screeninfo fixed{};
  fb_var_screeninfo variable{};
};

Screen screen(std::uint32_t bits) {
  testing::FakeFbState state;
  testing::set_screen(state, 8, 4, 2, bits);
  return {state.fixed, state.variable};
}

TEST(FbFormat, TheCommonLayoutsAreTheirFormats) {
  Screen s = screen(32);
  EXPECT_EQ(pixel_format_of("/dev/fb0", s.fixed, s.variable).value(), PixelFormat::xrgb8888);
  s.variable.transp = {24, 8, 0};
  EXPECT_EQ(pixel_format_of("/dev/fb0", s.fixed, s.variable).value(), PixelFormat::argb8888);
  s.variable.red = {0, 8, 0};
  s.variable.blue = {16, 8, 0};
  EXPECT_EQ(pixel_format_of("/dev/fb0", s.fixed, s.variable).value(), PixelFormat::abgr8888);
  s = screen(16);
  EXPECT_EQ(pixel_format_of("/dev/fb0", s.fixed, s.variable).value(), PixelFormat::rgb565);
  s.variable.red = {0, 5, 0};
  s.variable.blue = {11, 5, 0};
  EXPECT_EQ(pixel_format_of("/dev/fb0", s.fixed, s.variable).value(), PixelFormat::bgr565);
}

TEST(FbFormat, AnUnknownLayoutIsRefusedNamingTheDeviceAndTheBitfields) {
  Screen s = screen(32);
  s.variable.bits_per_pixel = 24;
  Result<PixelFormat> format = pixel_format_of("/dev/fb1", s.fixed, s.variable);
  ASSERT_FALSE(format);
  EXPECT_EQ(format.code(), ErrorCode::unsupported);
  EXPECT_NE(format.error().message.find("/dev/fb1"), std::string::npos);
  EXPECT_NE(format.error().message.find("24 bits per pixel, red 16/8, green 8/8, blue 0/8, transp 0/0"),
            std::string::npos)
      << format.error().message;

  s = screen(16);
  s.variable.green = {5, 5, 0};  // RGB555
  EXPECT_EQ(pixel_format_of("/dev/fb1", s.fixed, s.variable).code(), ErrorCode::unsupported);
  s = screen(32);
  s.variable.red.msb_right = 1;
  format = pixel_format_of("/dev/fb1", s.fixed, s.variable);
  ASSERT_FALSE(format);
  EXPECT_NE(format.error().message.find("red 16/8 (msb right)"), std::string::npos) << format.error().message;
}

TEST(FbFormat, PalettesGrayscaleAndPlanesAreRefused) {
  Screen s = screen(32);
  s.fixed.visual = FB_VISUAL_PSEUDOCOLOR;
  Result<PixelFormat> format = pixel_format_of("/dev/fb0", s.fixed, s.variable);
  ASSERT_FALSE(format);
  EXPECT_NE(format.error().message.find("palette"), std::string::npos);
  s = screen(32);
  s.fixed.type = FB_TYPE_PLANES;
  EXPECT_EQ(pixel_format_of("/dev/fb0", s.fixed, s.variable).code(), ErrorCode::unsupported);
  s = screen(32);
  s.variable.grayscale = 1;
  EXPECT_EQ(pixel_format_of("/dev/fb0", s.fixed, s.variable).code(), ErrorCode::unsupported);
  s = screen(32);
  s.variable.nonstd = 1;
  EXPECT_EQ(pixel_format_of("/dev/fb0", s.fixed, s.variable).code(), ErrorCode::unsupported);
}

}  // namespace
}  // namespace facet::fbdev
