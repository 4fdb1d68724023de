// The camera's Y'CbCr rule (backends/camera/ycbcr_rule.h) against a reference in
// double, for BT.601 and BT.709 in limited and full range: every Y' and a grid of
// Cb, Cr (each 3rd value and the ends), within the bound the header states of
// the exact value. Then the frame layouts (frame_convert.h): YUYV and NV12 with
// padded strides, to RGBA8 and RGB565, each texel the rule's value of the
// samples it takes; frames that do not fit their layout refused, naming why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "backends/camera/frame_convert.h"
#include "backends/camera/ycbcr_rule.h"
#include "runtime/backend/pixel_codec.h"

namespace facet::camera {
namespace {

struct Colorimetry {
  YcbcrEncoding encoding;
  Quantization quantization;
  double kr, kb;
  const char* name;
};

constexpr Colorimetry all[] = {
    {YcbcrEncoding::bt601, Quantization::limited, 0.299, 0.114, "BT.601 limited"},
    {YcbcrEncoding::bt601, Quantization::full, 0.299, 0.114, "BT.601 full"},
    {YcbcrEncoding::bt709, Quantization::limited, 0.2126, 0.0722, "BT.709 limited"},
    {YcbcrEncoding::bt709, Quantization::full, 0.2126, 0.0722, "BT.709 full"},
};

// The rule in real numbers, before rounding and clamping, scaled to 0..255.
struct Exact {
  double r, g, b;
};
Exact exact(const Colorimetry& c, int y, int cb, int cr) {
  const bool full = c.quantization == Quantization::full;
  const double luma = full ? y / 255.0 : (y - 16) / 219.0;
  const double pb = (cb - 128) / (full ? 255.0 : 224.0), pr = (cr - 128) / (full ? 255.0 : 224.0);
  const double kg = 1.0 - c.kr - c.kb;
  return {255.0 * (luma + 2.0 * (1.0 - c.kr) * pr),
          255.0 * (luma - 2.0 * c.kb * (1.0 - c.kb) / kg * pb - 2.0 * c.kr * (1.0 - c.kr) / kg * pr),
          255.0 * (luma + 2.0 * (1.0 - c.kb) * pb)};
}

// ycbcr_rule.h's bound: the factors' rounding moves a channel by less than this.
constexpr double factor_error = (255.0 + 128.0 + 128.0) / 131072.0;

double off_by(std::uint8_t got, double want) { return std::abs(double(got) - std::clamp(want, 0.0, 255.0)); }

TEST(YcbcrRule, EveryChannelIsTheExactValueRoundedWithinTheStatedBound) {
  for (const Colorimetry& c : all) {
    const YcbcrRule rule = ycbcr_rule(c.encoding, c.quantization);
    double worst = 0.0;
    long not_nearest = 0;
    for (int y = 0; y < 256; ++y)
      for (int cb = 0; cb < 256; cb = cb == 255 ? 256 : std::min(cb + 3, 255))
        for (int cr = 0; cr < 256; cr = cr == 255 ? 256 : std::min(cr + 3, 255)) {
          const Rgb8 got = to_rgb8(rule, y, cb, cr);
          const Exact want = exact(c, y, cb, cr);
          for (const auto& [g, w] : {std::pair{got.r, want.r}, {got.g, want.g}, {got.b, want.b}}) {
            const double d = off_by(g, w);
            worst = std::max(worst, d);
            if (d > 0.5) ++not_nearest;
          }
        }
    EXPECT_LE(worst, 0.5 + factor_error) << c.name;
    // Off the nearest value only in the thin band around halves: a handful.
    EXPECT_LT(not_nearest, 2000) << c.name;
  }
}

TEST(YcbcrRule, LimitedRangeBlackAndWhiteAreExact) {
  for (YcbcrEncoding e : {YcbcrEncoding::bt601, YcbcrEncoding::bt709}) {
    const YcbcrRule rule = ycbcr_rule(e, Quantization::limited);
    const Rgb8 black = to_rgb8(rule, 16, 128, 128), white = to_rgb8(rule, 235, 128, 128);
    EXPECT_EQ(black.r + black.g + black.b, 0);
    EXPECT_EQ(white.r + white.g + white.b, 3 * 255);
    const Rgb8 below = to_rgb8(rule, 0, 128, 128), above = to_rgb8(rule, 255, 128, 128);
    EXPECT_EQ(below.r, 0) << "footroom clamps";
    EXPECT_EQ(above.r, 255) << "headroom clamps";
  }
}

TEST(YcbcrRule, TheEncodingsDiffer) {
  // BT.601's red (limited: 81, 90, 240) is no longer red under BT.709's matrix.
  const Rgb8 as601 = to_rgb8(ycbcr_rule(YcbcrEncoding::bt601, Quantization::limited), 81, 90, 240);
  const Rgb8 as709 = to_rgb8(ycbcr_rule(YcbcrEncoding::bt709, Quantization::limited), 81, 90, 240);
  EXPECT_GE(as601.r, 254);
  EXPECT_LE(as601.g, 1);
  EXPECT_NE(as709.g, as601.g);
}

// A frame's samples with a value per position, so a layout mistake shows.
std::uint8_t sample(std::size_t i) { return std::uint8_t(16 + (i * 37) % 224); }

constexpr std::uint32_t width = 6, height = 4, padded = 16;  // 4 bytes of padding after each YUYV row

std::vector<std::uint8_t> frame_of(std::size_t bytes) {
  std::vector<std::uint8_t> f(bytes);
  for (std::size_t i = 0; i < bytes; ++i) f[i] = sample(i);
  return f;
}

std::uint32_t rgba_at(const std::vector<std::uint8_t>& out, std::uint32_t x, std::uint32_t y) {
  std::uint32_t v;
  std::memcpy(&v, &out[(std::size_t(y) * width + x) * 4], 4);
  return v;
}
std::uint32_t rgba_of(Rgb8 c) {
  const std::uint8_t bytes[4] = {c.r, c.g, c.b, 255};
  std::uint32_t v;
  std::memcpy(&v, bytes, 4);
  return v;
}

TEST(FrameConvert, YuyvPairsShareTheirChromaAndTheStrideIsHonoured) {
  const std::vector<std::uint8_t> bytes = frame_of(std::size_t(padded) * height);
  const YcbcrRule rule = ycbcr_rule(YcbcrEncoding::bt601, Quantization::limited);
  std::vector<std::uint8_t> rgba(width * height * 4);
  std::vector<std::uint16_t> rgb565(width * height);
  const FrameView frame{bytes.data(), bytes.size(), width, height, padded, FrameLayout::yuyv};
  ASSERT_TRUE(convert_frame(frame, rule, TextureFormat::rgba8, rgba.data()).ok());
  ASSERT_TRUE(convert_frame(frame, rule, TextureFormat::rgb565, rgb565.data()).ok());
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const std::uint8_t* pair = &bytes[y * padded + (x / 2) * 4];
      const Rgb8 want = to_rgb8(rule, pair[(x % 2) * 2], pair[1], pair[3]);
      EXPECT_EQ(rgba_at(rgba, x, y), rgba_of(want)) << x << ", " << y;
      EXPECT_EQ(rgb565[y * width + x], pixel_codec::pack565(want.r, want.g, want.b)) << x << ", " << y;
    }
}

TEST(FrameConvert, Nv12BlocksShareTheirChromaFromThePlaneAfterTheLuma) {
  constexpr std::uint32_t stride = 8;
  const std::vector<std::uint8_t> bytes = frame_of(std::size_t(stride) * height * 3 / 2);
  const YcbcrRule rule = ycbcr_rule(YcbcrEncoding::bt709, Quantization::full);
  std::vector<std::uint8_t> rgba(width * height * 4);
  const FrameView frame{bytes.data(), bytes.size(), width, height, stride, FrameLayout::nv12};
  ASSERT_TRUE(convert_frame(frame, rule, TextureFormat::rgba8, rgba.data()).ok());
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const std::uint8_t* chroma = &bytes[stride * height + (y / 2) * stride + (x / 2) * 2];
      const Rgb8 want = to_rgb8(rule, bytes[y * stride + x], chroma[0], chroma[1]);
      EXPECT_EQ(rgba_at(rgba, x, y), rgba_of(want)) << x << ", " << y;
    }
}

TEST(FrameConvert, FramesThatDoNotFitTheirLayoutAreRefused) {
  const std::vector<std::uint8_t> bytes = frame_of(std::size_t(padded) * height);
  const YcbcrRule rule = ycbcr_rule(YcbcrEncoding::bt601, Quantization::limited);
  std::vector<std::uint8_t> out(width * height * 4);
  const auto refusal = [&](FrameView f, TextureFormat format = TextureFormat::rgba8) {
    const Status s = convert_frame(f, rule, format, out.data());
    EXPECT_EQ(s.code(), ErrorCode::invalid_argument);
    return s.message();
  };
  EXPECT_EQ(refusal({bytes.data(), bytes.size() - 1, width, height, padded, FrameLayout::yuyv}),
            "camera frame: 63 bytes, short of the 64 its size and layout take");
  EXPECT_EQ(refusal({bytes.data(), bytes.size(), width, height, 10, FrameLayout::yuyv}),
            "camera frame: 6x4 with 10 bytes a line does not fit its pixel layout");
  EXPECT_EQ(refusal({bytes.data(), bytes.size(), 5, height, padded, FrameLayout::yuyv}),
            "camera frame: 5x4 with 16 bytes a line does not fit its pixel layout");
  EXPECT_EQ(refusal({bytes.data(), bytes.size(), width, 3, 6, FrameLayout::nv12}),
            "camera frame: 6x3 with 6 bytes a line does not fit its pixel layout");
  EXPECT_EQ(refusal({bytes.data(), bytes.size(), width, height, padded, FrameLayout::yuyv}, TextureFormat::l8),
            "camera frame: converts to rgba8 or rgb565 textures only");
}

}  // namespace
}  // namespace facet::camera
