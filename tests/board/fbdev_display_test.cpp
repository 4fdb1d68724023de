// facet's fbdev display (backends/display/fbdev) on vkms's fbdev emulation
// (/dev/fb0, "vkmsdrmfb", with drm_kms_helper.drm_fbdev_overalloc=200 for a
// virtual height of two screens): frames of a demo scene drawn by the software
// backend and presented by FBIOPAN_DISPLAY, the kernel's yoffset alternating
// between the two screens, the rows shown read back through a mapping of the
// test's own equal to the render, vkms's CRC of the last frame equal to the
// CRC of its pixels, no vsync wait after the emulation's blocking pan,
// FBIO_WAITFORVSYNC answered (ENOTTY for the armhf build: the compat ioctl
// lacks it), blanking, and the screen info put back on close. The console is put in KD_GRAPHICS meanwhile so that
// fbcon (its cursor) draws nothing into the framebuffer.
#include "backends/display/fbdev/fbdev_display.h"
#include "runtime/loop/clock.h"
#include "tests/board/board_device.h"
#include "tests/board/drm_crc_capture.h"
#include "tests/board/soft_scene_frames.h"
#include "tests/board/vkms_crc.h"

#include <fcntl.h>
#include <linux/fb.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace facet::board {
namespace {

constexpr const char* kNode = "/dev/fb0";
constexpr int kFrames = 6;

void print_line(void* /*user*/, std::string_view line) {
  std::printf("fbdev: %.*s\n", static_cast<int>(line.size()), line.data());
  std::fflush(stdout);
}

// The console in KD_GRAPHICS while the test runs, KD_TEXT again after.
class GraphicsConsole {
 public:
  GraphicsConsole() : tty_(open("/dev/tty0", O_RDWR | O_CLOEXEC)) {
    if (tty_.valid()) ioctl(tty_.get(), KDSETMODE, KD_GRAPHICS);
  }
  GraphicsConsole(const GraphicsConsole&) = delete;
  GraphicsConsole& operator=(const GraphicsConsole&) = delete;
  ~GraphicsConsole() {
    if (tty_.valid()) ioctl(tty_.get(), KDSETMODE, KD_TEXT);
  }

 private:
  UniqueFd tty_;
};

// The framebuffer as the test sees it, apart from the display: its screen
// info now and a mapping of its memory.
class FbView {
 public:
  FbView() : fd_(open(kNode, O_RDWR | O_CLOEXEC)) {
    if (!fd_.valid()) return;
    fb_fix_screeninfo fixed{};
    if (ioctl(fd_.get(), FBIOGET_FSCREENINFO, &fixed) != 0) return;
    line_length_ = fixed.line_length;
    size_ = fixed.smem_len;
    void* memory = mmap(nullptr, size_, PROT_READ, MAP_SHARED, fd_.get(), 0);
    if (memory != MAP_FAILED) memory_ = static_cast<const std::uint8_t*>(memory);
  }
  FbView(const FbView&) = delete;
  FbView& operator=(const FbView&) = delete;
  ~FbView() {
    if (memory_) munmap(const_cast<std::uint8_t*>(memory_), size_);
  }
  bool valid() const { return memory_ != nullptr; }
  int wait_for_vsync() const {
    std::uint32_t output = 0;
    return ioctl(fd_.get(), FBIO_WAITFORVSYNC, &output) == 0 ? 0 : errno;
  }
  fb_var_screeninfo variable() const {
    fb_var_screeninfo v{};
    ioctl(fd_.get(), FBIOGET_VSCREENINFO, &v);
    return v;
  }
  // Whether the rows from `yoffset` hold the image, row for row.
  ::testing::AssertionResult shows(std::uint32_t yoffset, const ColorSurface& image) const {
    const std::size_t row_bytes = std::size_t(image.width) * 4;
    for (std::int32_t y = 0; y < image.height; ++y) {
      const std::uint8_t* shown = memory_ + (std::size_t(yoffset) + std::size_t(y)) * line_length_;
      const auto* drawn = static_cast<const std::uint8_t*>(image.pixels) + std::size_t(y) * image.stride_bytes;
      if (std::memcmp(shown, drawn, row_bytes) != 0)
        return ::testing::AssertionFailure() << "row " << y << " from yoffset " << yoffset << " differs";
    }
    return ::testing::AssertionSuccess();
  }

 private:
  UniqueFd fd_;
  std::uint32_t line_length_ = 0;
  std::size_t size_ = 0;
  const std::uint8_t* memory_ = nullptr;
};

class FbdevDisplayVkms : public ::testing::Test {
 protected:
  void SetUp() override {
    const bool found = access(kNode, F_OK) == 0;
    FACET_REQUIRE_DEVICE(found, std::string(kNode) + " is not there (vkms's fbdev emulation)");
  }
};

std::unique_ptr<fbdev::FbdevDisplay> open_fb0(loop::Clock& clock) {
  fbdev::FbdevDisplayDesc desc;
  desc.display.device = kNode;
  desc.clock = &clock;
  desc.log = {print_line, nullptr};
  auto opened = fbdev::FbdevDisplay::open(std::move(desc));
  EXPECT_TRUE(opened) << opened.error().message;
  return opened ? std::move(*opened) : nullptr;
}

std::uint32_t image_crc(const ColorSurface& image) {
  const std::size_t pitch = std::size_t(image.stride_bytes) / 4;
  return vkms_frame_crc_xrgb8888({static_cast<const std::uint32_t*>(image.pixels), pitch * image.height},
                                 std::size_t(image.width), std::size_t(image.height), pitch);
}

// The CRC of the latest frames vkms composed, after the last present has had
// time to reach its buffer (the emulation's damage worker).
std::optional<std::uint32_t> settled_crc() {
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  CrcCapture capture(0, 0, "auto");
  if (!capture.error().empty()) {
    ADD_FAILURE() << capture.error();
    return std::nullopt;
  }
  std::optional<std::uint32_t> crc;
  for (int i = 0; i < 5; ++i)
    if (auto entry = capture.next(2000)) crc = entry->crc;
  return crc;
}

TEST_F(FbdevDisplayVkms, PansBetweenTwoScreensAndShowsTheSoftwareRender) {
  GraphicsConsole console;
  FbView view;
  ASSERT_TRUE(view.valid()) << "mapping " << kNode;
  const fb_var_screeninfo found = view.variable();
  loop::SteadyClock clock;
  std::unique_ptr<fbdev::FbdevDisplay> display = open_fb0(clock);
  ASSERT_TRUE(display);
  const display::DisplayInfo& info = display->info();
  std::printf("fbdev: %s %dx%d %s, virtual height %u, %d buffers, refresh %u mHz\n", display->output().id.c_str(),
              info.width, info.height, pixel_format_name(info.format), display->output().virtual_height,
              info.buffer_count, info.refresh_mhz);
  ASSERT_EQ(info.format, PixelFormat::xrgb8888);
  ASSERT_TRUE(display->output().panning) << "drm_fbdev_overalloc=200 gives a virtual height of two screens";

  SoftSceneFrames scene("cube");
  ASSERT_TRUE(scene.error().empty()) << scene.error();
  std::vector<std::uint32_t> offsets;
  std::int64_t acquire_ns = 0, present_ns = 0;
  for (int frame = 1; frame <= kFrames; ++frame) {
    const std::int64_t before_acquire = clock.now_ns();
    auto target = display->acquire();
    acquire_ns += clock.now_ns() - before_acquire;
    ASSERT_TRUE(target) << target.error().message;
    ASSERT_TRUE(scene.draw(target->cpu.color, std::uint32_t(frame)));
    const std::int64_t before_present = clock.now_ns();
    ASSERT_TRUE(display->present());
    present_ns += clock.now_ns() - before_present;
    const std::uint32_t yoffset = view.variable().yoffset;
    offsets.push_back(yoffset);
    ASSERT_EQ(yoffset, std::uint32_t(target->buffer) * std::uint32_t(info.mode_height)) << "frame " << frame;
    ASSERT_TRUE(view.shows(yoffset, target->cpu.color)) << "frame " << frame;
    if (frame == kFrames) {
      const std::optional<std::uint32_t> crc = settled_crc();
      ASSERT_TRUE(crc) << "no CRC from vkms";
      EXPECT_EQ(*crc, image_crc(target->cpu.color)) << "vkms's CRC of the panned screen";
    }
  }
  std::printf(
      "fbdev figures (%s): %d frames at %dx%d, present (copy into the back screen + FBIOPAN_DISPLAY) %.2f ms, "
      "acquire %.2f ms a frame\n",
      sizeof(void*) == 8 ? "aarch64" : "armhf", kFrames, info.width, info.height, double(present_ns) / kFrames / 1e6,
      double(acquire_ns) / kFrames / 1e6);
  for (std::size_t i = 1; i < offsets.size(); ++i) EXPECT_NE(offsets[i], offsets[i - 1]) << "frame " << i + 1;
  // DRM's emulation pans by a blocking atomic commit: the display does not
  // wait again for the refresh the pan already waited for.
  EXPECT_TRUE(display->output().pan_shows);
  EXPECT_EQ(display->vsync().waits(), 0u);
  EXPECT_EQ(display->timing().flips, std::uint64_t(kFrames));
  const int vsync = view.wait_for_vsync();
  std::printf("fbdev: FBIO_WAITFORVSYNC answers %s\n", vsync == 0 ? "at the vblank" : std::strerror(vsync));
  if (sizeof(void*) == 8) {
    EXPECT_EQ(vsync, 0) << "vkms's emulation waits for a vblank (drm_fb_helper_ioctl)";
  } else {
    // A 32-bit program on the arm64 kernel: fbmem's fb_compat_ioctl passes
    // only the FBIOGET/PUT/PAN/BLANK calls on, and DRM's emulation has no
    // fb_compat_ioctl, so FBIO_WAITFORVSYNC is ENOTTY there.
    EXPECT_EQ(vsync, ENOTTY) << "FBIO_WAITFORVSYNC through the compat ioctl";
  }
  display.reset();
  EXPECT_EQ(view.variable().yoffset, found.yoffset) << "the rows found, shown again on close";
  EXPECT_EQ(view.variable().yres_virtual, found.yres_virtual);
}

TEST_F(FbdevDisplayVkms, BlanksAndUnblanks) {
  GraphicsConsole console;
  loop::SteadyClock clock;
  std::unique_ptr<fbdev::FbdevDisplay> display = open_fb0(clock);
  ASSERT_TRUE(display);
  Status off = display->set_power(false);
  ASSERT_TRUE(off) << off.message();
  EXPECT_FALSE(display->powered());
  auto target = display->acquire();  // frames go on while it is blanked
  ASSERT_TRUE(target);
  ASSERT_TRUE(display->present());
  Status on = display->set_power(true);
  ASSERT_TRUE(on) << on.message();
  EXPECT_TRUE(display->powered());
}

}  // namespace
}  // namespace facet::board
