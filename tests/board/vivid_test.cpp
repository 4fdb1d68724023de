// Camera conformance on vivid, through facet's own capture (backends/camera's
// V4l2Camera): YUYV 640x480 by mmap streaming, the format as the driver set
// it, and the default test pattern's eight colour bars checked colour by
// colour against v4l2-tpg's 75% bars in the Y'CbCr the format reports, with
// vivid's on-screen text off. Latest-frame semantics: taken with gaps between,
// the sequence numbers only increase and every frame not taken is counted as
// dropped.
#include <linux/videodev2.h>
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "backends/camera/v4l2_camera.h"
#include "tests/board/board_device.h"
#include "tests/board/vivid_bars.h"
#include "tests/board/vivid_controls.h"

namespace facet::board {
namespace {

using camera::V4l2Camera;

constexpr std::uint32_t kWidth = 640, kHeight = 480;
constexpr int kFrameTimeoutMs = 5000;
// v4l2-tpg converts through 12-bit fixed point: within 3 levels of the exact value.
constexpr int kTolerance = 3;

// Waits for the fd and takes the newest frame; false when none came in time.
bool next_frame(V4l2Camera& camera) {
  for (int waited = 0; waited < kFrameTimeoutMs; waited += 100) {
    pollfd ready{camera.fd(), POLLIN, 0};
    ::poll(&ready, 1, 100);
    Result<bool> taken = camera.take_latest();
    if (!taken) {
      ADD_FAILURE() << taken.error().message;
      return false;
    }
    if (*taken) return true;
  }
  return false;
}

class Vivid : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<std::unique_ptr<V4l2Camera>> opened =
        V4l2Camera::open({"vivid", camera::fourcc("YUYV"), kWidth, kHeight, 30, 4});
    FACET_REQUIRE_DEVICE(opened.ok(), opened ? "" : opened.error().message);
    camera_ = std::move(*opened);
    const std::string osd = set_menu_control(camera_->format().path, "OSD Text Mode", "None");
    ASSERT_EQ(osd, "");
  }

  // A few frames, keeping the last: the first may predate the controls.
  void capture_frames(int count) {
    for (int i = 0; i < count; ++i) ASSERT_TRUE(next_frame(*camera_)) << camera_->format().path;
  }

  std::unique_ptr<V4l2Camera> camera_;
};

// The mean Y'CbCr of a 16x16 block around (x, y) of a YUYV frame.
Ycbcr8 block_mean(const std::uint8_t* frame, std::uint32_t bytes_per_line, std::uint32_t x, std::uint32_t y) {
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
  const camera::CameraFormat& format = camera_->format();
  ASSERT_EQ(format.fourcc, static_cast<std::uint32_t>(V4L2_PIX_FMT_YUYV)) << format.path;
  ASSERT_EQ(format.width, kWidth);
  ASSERT_EQ(format.height, kHeight);
  EXPECT_GE(format.bytes_per_line, kWidth * 2);
  EXPECT_GE(format.buffers, 3u);
  capture_frames(3);
  EXPECT_EQ(camera_->frame().size, static_cast<std::size_t>(format.bytes_per_line) * kHeight);
  EXPECT_GT(camera_->frame().timestamp_ns, 0);
}

TEST_F(Vivid, DefaultPatternHasTheSeventyFivePercentColourBars) {
  const camera::CameraFormat& format = camera_->format();
  capture_frames(3);
  ASSERT_EQ(camera_->frame().size, static_cast<std::size_t>(format.bytes_per_line) * kHeight);
  const auto& bars = colour_bars_75();
  const std::uint32_t bar_width = kWidth / bars.size();
  // With the OSD text off, the top rows are bars too.
  for (std::uint32_t row : {kHeight / 8, kHeight * 3 / 4}) {
    for (std::size_t i = 0; i < bars.size(); ++i) {
      const Ycbcr8 want = to_ycbcr(bars[i].rgb, format.encoding == camera::YcbcrEncoding::bt709,
                                   format.quantization == camera::Quantization::full);
      const Ycbcr8 got = block_mean(camera_->frame().bytes, format.bytes_per_line,
                                    bar_width * static_cast<std::uint32_t>(i) + bar_width / 2, row);
      EXPECT_LE(std::abs(got.y - want.y), kTolerance) << bars[i].name << " bar, row " << row << ": Y' " << got.y;
      EXPECT_LE(std::abs(got.cb - want.cb), kTolerance) << bars[i].name << " bar, row " << row << ": Cb " << got.cb;
      EXPECT_LE(std::abs(got.cr - want.cr), kTolerance) << bars[i].name << " bar, row " << row << ": Cr " << got.cr;
    }
  }
}

// Taken 300 ms apart at 30 frames/s, frames are drained past: the newest only,
// never one twice, never one older, and the ones skipped counted.
TEST_F(Vivid, TheNewestFrameIsTakenAndTheOthersCountedAsDropped) {
  ASSERT_TRUE(next_frame(*camera_));
  const std::uint32_t first = camera_->frame().sequence;
  const std::uint64_t frames_before = camera_->counts().frames, dropped_before = camera_->counts().dropped;
  std::uint32_t last = first;
  for (int i = 0; i < 6; ++i) {
    ::usleep(300 * 1000);
    ASSERT_TRUE(next_frame(*camera_));
    EXPECT_GT(camera_->frame().sequence, last) << "take " << i;
    last = camera_->frame().sequence;
  }
  const std::uint64_t taken = camera_->counts().frames - frames_before;
  const std::uint64_t dropped = camera_->counts().dropped - dropped_before;
  EXPECT_EQ(taken, 6u);
  EXPECT_EQ(taken + dropped, std::uint64_t(last - first)) << "every frame after the first taken or dropped";
  EXPECT_GT(dropped, 0u) << "300 ms between takes skips frames";
}

}  // namespace
}  // namespace facet::board
