// Camera conformance on vivid: YUYV 640x480 frames captured by mmap streaming,
// and the default test pattern's eight colour bars checked colour by colour
// against v4l2-tpg's 75% bars in the Y'CbCr the format reports.
#include "tests/board/vivid_bars.h"
#include "tests/board/vivid_capture.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace facet::board {
namespace {

constexpr std::uint32_t kWidth = 640, kHeight = 480;
constexpr int kFrameTimeoutMs = 5000;
// v4l2-tpg converts through 12-bit fixed point: within 3 levels of the exact value.
constexpr int kTolerance = 3;

class Vivid : public ::testing::Test {
 protected:
  void SetUp() override {
    capture_ = std::make_unique<VideoCapture>("vivid");
    FACET_REQUIRE_DEVICE(capture_->error().empty(), capture_->error());
    ASSERT_TRUE(capture_->set_format(kWidth, kHeight, V4L2_PIX_FMT_YUYV)) << capture_->error();
  }

  // Captures a few frames and keeps the last: the first may predate the format.
  std::vector<std::uint8_t> capture_frame() {
    std::vector<std::uint8_t> frame;
    EXPECT_TRUE(capture_->start(4)) << capture_->error();
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(capture_->next_frame(frame, kFrameTimeoutMs)) << capture_->error();
    }
    return frame;
  }

  std::unique_ptr<VideoCapture> capture_;
};

// The mean Y'CbCr of a 16x16 block around (x, y) of a YUYV frame.
Ycbcr8 block_mean(const std::vector<std::uint8_t>& frame, std::uint32_t bytes_per_line, std::uint32_t x,
                  std::uint32_t y) {
  long sum_y = 0, sum_cb = 0, sum_cr = 0, pairs = 0;
  for (std::uint32_t row = y - 8; row < y + 8; ++row) {
    for (std::uint32_t pair = (x - 8) / 2; pair < (x + 8) / 2; ++pair) {
      const std::uint8_t* yuyv = &frame[row * bytes_per_line + pair * 4];
      sum_y += yuyv[0] + yuyv[2];
      sum_cb += yuyv[1];
      sum_cr += yuyv[3];
      ++pairs;
    }
  }
  return {static_cast<int>(sum_y / (2 * pairs)), static_cast<int>(sum_cb / pairs), static_cast<int>(sum_cr / pairs)};
}

TEST_F(Vivid, CapturesYuyv640x480ByMmapStreaming) {
  const v4l2_pix_format& format = capture_->format();
  ASSERT_EQ(format.pixelformat, static_cast<std::uint32_t>(V4L2_PIX_FMT_YUYV)) << capture_->path();
  ASSERT_EQ(format.width, kWidth);
  ASSERT_EQ(format.height, kHeight);
  EXPECT_GE(format.bytesperline, kWidth * 2);
  const auto frame = capture_frame();
  EXPECT_EQ(frame.size(), static_cast<std::size_t>(format.bytesperline) * kHeight);
}

TEST_F(Vivid, DefaultPatternHasTheSeventyFivePercentColourBars) {
  const v4l2_pix_format format = capture_->format();
  const std::uint32_t encoding = format.ycbcr_enc == V4L2_YCBCR_ENC_DEFAULT
                                     ? static_cast<std::uint32_t>(V4L2_MAP_YCBCR_ENC_DEFAULT(format.colorspace))
                                     : format.ycbcr_enc;
  ASSERT_TRUE(encoding == V4L2_YCBCR_ENC_601 || encoding == V4L2_YCBCR_ENC_709)
      << capture_->path() << " reports Y'CbCr encoding " << encoding << ", which this test does not compute";
  const std::uint32_t quantization =
      format.quantization == V4L2_QUANTIZATION_DEFAULT
          ? static_cast<std::uint32_t>(V4L2_MAP_QUANTIZATION_DEFAULT(false, format.colorspace, encoding))
          : format.quantization;
  const auto frame = capture_frame();
  ASSERT_EQ(frame.size(), static_cast<std::size_t>(format.bytesperline) * kHeight);
  const auto& bars = colour_bars_75();
  const std::uint32_t bar_width = kWidth / bars.size();
  // Three quarters down: below the text vivid writes over the top of the frame.
  const std::uint32_t row = kHeight * 3 / 4;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const Ycbcr8 want =
        to_ycbcr(bars[i].rgb, encoding == V4L2_YCBCR_ENC_709, quantization == V4L2_QUANTIZATION_FULL_RANGE);
    const Ycbcr8 got =
        block_mean(frame, format.bytesperline, bar_width * static_cast<std::uint32_t>(i) + bar_width / 2, row);
    EXPECT_LE(std::abs(got.y - want.y), kTolerance) << bars[i].name << " bar: Y' " << got.y << ", want " << want.y;
    EXPECT_LE(std::abs(got.cb - want.cb), kTolerance) << bars[i].name << " bar: Cb " << got.cb << ", want " << want.cb;
    EXPECT_LE(std::abs(got.cr - want.cr), kTolerance) << bars[i].name << " bar: Cr " << got.cr << ", want " << want.cr;
  }
}

}  // namespace
}  // namespace facet::board
