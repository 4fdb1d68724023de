// MJPEG frames from files (tests/data/camera, made by cjpeg: see README.md
// there): decoded with libjpeg-turbo to Y'CbCr (mjpeg_decoder.h) and converted
// by facet's rule in full range, as JFIF says; the eight 75% bars come back
// within JPEG's loss, and a 640x480 frame gives the same bytes on every CPU.
// A truncated frame, one of another size and bytes that are
// no JPEG are refused, naming libjpeg's reason.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "backends/camera/frame_convert.h"
#include "backends/camera/mjpeg_decoder.h"
#include "tests/support/test_paths.h"

namespace facet::camera {
namespace {

constexpr std::uint32_t width = 64, height = 48;
// Quality 95 keeps a bar's centre within a few levels; the edges ring more.
constexpr int tolerance = 6;

std::vector<std::uint8_t> read_file(const std::string& name) {
  std::ifstream in(test::source_dir() + "/tests/data/camera/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Bar {
  int r, g, b;
};
constexpr Bar bars[8] = {{191, 191, 191}, {191, 191, 0}, {0, 191, 191}, {0, 191, 0},
                         {191, 0, 191},   {191, 0, 0},   {0, 0, 191},   {0, 0, 0}};

void expect_bars(const std::string& file) {
  const std::vector<std::uint8_t> jpeg = read_file(file);
  ASSERT_FALSE(jpeg.empty()) << file;
  MjpegDecoder decoder;
  std::vector<std::uint8_t> ycbcr(width * height * 3), rgba(width * height * 4);
  const Status decoded = decoder.decode(jpeg.data(), jpeg.size(), width, height, ycbcr.data());
  ASSERT_TRUE(decoded.ok()) << file << ": " << decoded.message();
  const FrameView frame{ycbcr.data(), ycbcr.size(), width, height, width * 3, FrameLayout::ycbcr444};
  ASSERT_TRUE(
      convert_frame(frame, ycbcr_rule(YcbcrEncoding::bt601, Quantization::full), TextureFormat::rgba8, rgba.data())
          .ok());
  for (std::uint32_t i = 0; i < 8; ++i) {
    const std::uint8_t* p = &rgba[(std::size_t(height / 2) * width + i * 8 + 4) * 4];
    EXPECT_LE(std::abs(p[0] - bars[i].r), tolerance) << file << " bar " << i << " R " << int(p[0]);
    EXPECT_LE(std::abs(p[1] - bars[i].g), tolerance) << file << " bar " << i << " G " << int(p[1]);
    EXPECT_LE(std::abs(p[2] - bars[i].b), tolerance) << file << " bar " << i << " B " << int(p[2]);
    EXPECT_EQ(p[3], 255);
  }
}

TEST(Mjpeg, FramesOfTheCamerasChromaSubsamplingsDecodeToTheBars) {
  expect_bars("bars_422.jpg");
  expect_bars("bars_420.jpg");
}

TEST(Mjpeg, TheSameFrameDecodesToTheSameBytesEveryTime) {
  const std::vector<std::uint8_t> jpeg = read_file("bars_422.jpg");
  MjpegDecoder decoder;
  std::vector<std::uint8_t> first(width * height * 3), second(width * height * 3, 1);
  ASSERT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), width, height, first.data()).ok());
  ASSERT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), width, height, second.data()).ok());
  EXPECT_EQ(first, second);
}

// FNV-1a of the bytes.
std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

// The bytes every CPU gives (libjpeg-turbo's integer DCT and upsampling are
// exact in its SIMD code too, and the rule is integer): the hash is the one
// x86-64 gives, and the aarch64, armhf and armel builds run this test.
TEST(Mjpeg, TheBytesAreTheSameOnEveryCpu) {
  const std::vector<std::uint8_t> jpeg = read_file("noisy_bars_640x480_422.jpg");
  ASSERT_FALSE(jpeg.empty());
  MjpegDecoder decoder;
  std::vector<std::uint8_t> ycbcr(640 * 480 * 3), rgba(640 * 480 * 4);
  ASSERT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), 640, 480, ycbcr.data()).ok());
  const FrameView frame{ycbcr.data(), ycbcr.size(), 640, 480, 640 * 3, FrameLayout::ycbcr444};
  ASSERT_TRUE(
      convert_frame(frame, ycbcr_rule(YcbcrEncoding::bt601, Quantization::full), TextureFormat::rgba8, rgba.data())
          .ok());
  EXPECT_EQ(fnv1a(ycbcr), 0x25bf29c77f8d99ceull);
  EXPECT_EQ(fnv1a(rgba), 0x0d809363b27c428bull);
}

TEST(Mjpeg, BadFramesAreRefusedAndTheDecoderGoesOn) {
  const std::vector<std::uint8_t> jpeg = read_file("bars_420.jpg");
  MjpegDecoder decoder;
  std::vector<std::uint8_t> out(width * height * 3);
  const Status truncated = decoder.decode(jpeg.data(), jpeg.size() / 2, width, height, out.data());
  EXPECT_EQ(truncated.code(), ErrorCode::bad_format);
  EXPECT_NE(truncated.message().find("MJPEG frame: "), std::string::npos) << truncated.message();
  const Status other_size = decoder.decode(jpeg.data(), jpeg.size(), width * 2, height, out.data());
  EXPECT_EQ(other_size.message(), "MJPEG frame: a JPEG of another size");
  const std::uint8_t noise[64] = {1, 2, 3};
  const Status no_jpeg = decoder.decode(noise, sizeof noise, width, height, out.data());
  EXPECT_EQ(no_jpeg.code(), ErrorCode::bad_format) << no_jpeg.message();
  EXPECT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), width, height, out.data()).ok());
}

}  // namespace
}  // namespace facet::camera
