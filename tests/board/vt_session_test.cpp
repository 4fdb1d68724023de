// The console around facet's DRM display on the board (vkms's fbdev
// emulation gives the VTs a console): a VtSession puts the VT in front in
// KD_GRAPHICS with the keyboard off and back as found; on a VT it owns,
// switching to another VT and back goes through VT_PROCESS, its signals read
// from a signalfd in the loop's poll set, DRM master dropped on release and
// taken again on acquire, after which frames reach vkms's CRC again. The exit
// harness: framebuffer A set on the CRTC, a forked facet program (DRM
// display, VT session, frame loop) ended with SIGTERM, A back on the CRTC
// (drmModeGetCrtc's buffer_id, which fbcon's own restore would not give) and
// the VT back in KD_TEXT.
#include <fcntl.h>
#include <linux/kd.h>
#include <linux/vt.h>
#include <poll.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "backends/display/drm/drm_display.h"
#include "backends/display/vt/vt_session.h"
#include "backends/loop/event_loop.h"
#include "backends/loop/frame_loop.h"
#include "runtime/loop/clock.h"
#include "tests/board/drm_card.h"
#include "tests/board/drm_crc_capture.h"
#include "tests/board/drm_display_board.h"
#include "tests/board/vkms_crc.h"

namespace facet::board {
namespace {

constexpr int kWaitMs = 5000;

// The VT in front, by /dev/tty0; 0 when there is none.
int front_vt() {
  UniqueFd tty0(::open("/dev/tty0", O_RDWR | O_CLOEXEC | O_NOCTTY));
  vt_stat state{};
  return tty0.valid() && ioctl(tty0.get(), VT_GETSTATE, &state) == 0 ? state.v_active : 0;
}

struct ConsoleModes {
  int kd = -1;
  int keyboard = -1;
};

ConsoleModes console_modes(int vt) {
  ConsoleModes modes;
  UniqueFd tty(::open(vt::vt_path(vt).c_str(), O_RDWR | O_CLOEXEC | O_NOCTTY));
  if (tty.valid()) {
    ioctl(tty.get(), KDGETMODE, &modes.kd);
    ioctl(tty.get(), KDGKBMODE, &modes.keyboard);
  }
  return modes;
}

class VtBoard : public VkmsDisplayTest {
 protected:
  void SetUp() override {
    VkmsDisplayTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    vt_ = front_vt();
    FACET_REQUIRE_DEVICE(vt_ > 0, "no virtual terminal: /dev/tty0 answers no VT_GETSTATE");
  }
  int vt_ = 0;
};

void print_line(void*, std::string_view line) {
  std::printf("vt: %.*s\n", static_cast<int>(line.size()), line.data());
  std::fflush(stdout);
}

TEST_F(VtBoard, TheVtInFrontIsInGraphicsModeWithTheKeyboardOffAndPutBack) {
  const ConsoleModes before = console_modes(vt_);
  ASSERT_EQ(before.kd, KD_TEXT) << "the board's console starts in text mode";
  {
    vt::VtSessionDesc desc;
    desc.log = {print_line, nullptr};
    auto session = vt::VtSession::open(desc);
    ASSERT_TRUE(session.ok()) << session.error().message;
    EXPECT_EQ((*session)->owner(), vt::VtOwner::foreground) << "the test's stdin is the serial console";
    EXPECT_EQ((*session)->tty(), vt::vt_path(vt_));
    EXPECT_FALSE((*session)->switching());
    const ConsoleModes during = console_modes(vt_);
    EXPECT_EQ(during.kd, KD_GRAPHICS);
    EXPECT_EQ(during.keyboard, K_OFF);
  }
  const ConsoleModes after = console_modes(vt_);
  EXPECT_EQ(after.kd, before.kd);
  EXPECT_EQ(after.keyboard, before.keyboard);
}

struct Switching {
  drm::DrmDisplay* display = nullptr;
  int releases = 0, acquires = 0;
  bool master_after_release = true, master_after_acquire = false;
  std::string error;
};

void on_release(void* user) {
  auto& state = *static_cast<Switching*>(user);
  ++state.releases;
  if (Status suspended = state.display->suspend(); !suspended) state.error = suspended.message();
  state.master_after_release = drmIsMaster(state.display->event_fd()) != 0;
}

void on_acquire(void* user) {
  auto& state = *static_cast<Switching*>(user);
  ++state.acquires;
  if (Status resumed = state.display->resume(); !resumed) state.error = resumed.message();
  state.master_after_acquire = drmIsMaster(state.display->event_fd()) != 0;
}

// Waits in the loop until `done` or kWaitMs.
template <typename Done>
bool wait_in_loop(loop::EventLoop& events, Done done) {
  loop::SteadyClock clock;
  const std::int64_t give_up = clock.now_ns() + std::int64_t{kWaitMs} * 1000000;
  while (!done() && clock.now_ns() < give_up) {
    if (!events.wait_until(clock.now_ns() + 10'000'000).ok()) return false;
  }
  return done();
}

::testing::AssertionResult flip_frame(drm::DrmDisplay& display, std::uint32_t color, std::uint32_t& crc) {
  auto target = display.acquire();
  if (!target) return ::testing::AssertionFailure() << target.error().message;
  const ColorSurface& surface = target->cpu.color;
  auto* pixels = static_cast<std::uint32_t*>(surface.pixels);
  std::fill(pixels, pixels + std::size_t(surface.stride_bytes / 4) * surface.height, color);
  crc = vkms_frame_crc_xrgb8888({pixels, std::size_t(surface.stride_bytes / 4) * surface.height}, surface.width,
                                surface.height, std::size_t(surface.stride_bytes / 4));
  if (Status presented = display.present(); !presented) return ::testing::AssertionFailure() << presented.message();
  return wait_all_flips(display);
}

TEST_F(VtBoard, SwitchingAwayDropsDrmMasterAndComingBackShowsFramesAgain) {
  auto opened = drm::DrmDisplay::open(vkms_desc("640x480"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  drm::DrmDisplay& display = **opened;
  auto events = loop::EventLoop::create();
  ASSERT_TRUE(events.ok()) << events.error().message;
  Switching state;
  state.display = &display;
  vt::VtSessionDesc desc;
  desc.tty = vt::vt_path(vt_);  // named: this process's own VT, switching is its to handle
  desc.events = events->get();
  desc.release = on_release;
  desc.acquire = on_acquire;
  desc.user = &state;
  desc.log = {print_line, nullptr};
  auto session = vt::VtSession::open(desc);
  ASSERT_TRUE(session.ok()) << session.error().message;
  ASSERT_TRUE((*session)->switching());
  std::uint32_t crc = 0;
  ASSERT_TRUE(flip_frame(display, 0x00336699u, crc));

  const int other = vt_ == 1 ? 2 : 1;
  UniqueFd tty(::open(vt::vt_path(vt_).c_str(), O_RDWR | O_CLOEXEC | O_NOCTTY));
  ASSERT_EQ(ioctl(tty.get(), VT_ACTIVATE, other), 0) << errno_message("VT_ACTIVATE " + std::to_string(other));
  ASSERT_TRUE(wait_in_loop(**events, [&] { return front_vt() == other; }))
      << "the switch to VT " << other << " did not happen: releases " << state.releases;
  EXPECT_EQ(state.releases, 1);
  EXPECT_FALSE(state.master_after_release) << "DRM master kept while another VT is in front";
  EXPECT_FALSE((*session)->in_front());
  // Frames go on, shown nowhere, without master.
  ASSERT_TRUE(flip_frame(display, 0x00ff0000u, crc));

  ASSERT_EQ(ioctl(tty.get(), VT_ACTIVATE, vt_), 0) << errno_message("VT_ACTIVATE back");
  ASSERT_TRUE(wait_in_loop(**events, [&] { return state.acquires == 1; })) << "no acquire signal came";
  EXPECT_EQ(front_vt(), vt_);
  EXPECT_TRUE(state.master_after_acquire);
  EXPECT_TRUE(state.error.empty()) << state.error;
  CrcCapture capture(card_minor(display.info().device), display.output().crtc.index, "auto");
  ASSERT_TRUE(capture.error().empty()) << capture.error();
  ASSERT_TRUE(flip_frame(display, 0x0000aa00u, crc));
  const auto sequence = static_cast<std::uint32_t>(display.timing().last.sequence);
  for (;;) {
    const auto entry = capture.next(kWaitMs);
    ASSERT_TRUE(entry) << capture.error();
    if (entry->frame < sequence) continue;
    EXPECT_EQ(entry->crc, crc) << "the frame after coming back";
    break;
  }
}

// The forked facet program: DRM display, VT session, frame loop, until SIGTERM.
// Writes one byte to `ready` after 10 frames; exits 0 after a clean quit.
int run_facet_until_sigterm(int ready) {
  auto events = loop::EventLoop::create();
  if (!events) return 10;
  drm::DrmDisplayDesc desc = vkms_desc("640x480");
  auto display = drm::DrmDisplay::open(desc);
  if (!display) return 11;
  vt::VtSessionDesc vt_desc;
  vt_desc.log = {print_line, nullptr};
  auto session = vt::VtSession::open(vt_desc);
  if (!session) return 12;
  struct App {
    int ready;
    std::uint64_t frames = 0;
  } app{ready};
  loop::FrameApp frame_app;
  frame_app.user = &app;
  frame_app.render = [](const display::Target& target, display::PresentDesc&, void* user) -> Status {
    auto& state = *static_cast<App*>(user);
    auto* pixels = static_cast<std::uint8_t*>(target.cpu.color.pixels);
    std::memset(pixels, static_cast<int>(target.frame & 0xff),
                std::size_t(target.cpu.color.stride_bytes) * target.cpu.color.height);
    if (++state.frames == 10 && ::write(state.ready, "r", 1) != 1)
      return make_error(ErrorCode::file_unwritable, "the ready pipe");
    return Status::success();
  };
  const Result<loop::LoopEnd> end = run_game_loop(**display, **events, frame_app, 0);
  if (!end) return 13;
  if (*end != loop::LoopEnd::quit || (*events)->quit_signal() != SIGTERM) return 14;
  return 0;  // the frame loop, the session and the display close in that order: CRTC, KD_TEXT
}

std::uint32_t crtc_framebuffer(const DrmCard& card, std::uint16_t* width = nullptr) {
  drmModeCrtc* crtc = drmModeGetCrtc(card.fd.get(), card.crtc_id);
  const std::uint32_t id = crtc != nullptr ? crtc->buffer_id : 0;
  if (width != nullptr) *width = crtc != nullptr ? crtc->mode.hdisplay : 0;
  drmModeFreeCrtc(crtc);
  return id;
}

TEST_F(VtBoard, SigtermPutsFramebufferABackOnTheCrtcAndTheConsoleInText) {
  std::string error;
  auto card = open_connected_card("vkms", error);
  ASSERT_NE(card, nullptr) << error;
  const drmModeModeInfo mode = mode_or_preferred(*card, 800, 600);
  auto a = DumbBuffer::create(card->fd.get(), mode.hdisplay, mode.vdisplay, error);
  ASSERT_NE(a, nullptr) << error;
  drmModeModeInfo set = mode;
  ASSERT_EQ(drmModeSetCrtc(card->fd.get(), card->crtc_id, a->framebuffer(), 0, 0, &card->connector_id, 1, &set), 0)
      << errno_message("drmModeSetCrtc A");
  ASSERT_EQ(drmDropMaster(card->fd.get()), 0) << errno_message("drmDropMaster");
  int pipe_fds[2];
  ASSERT_EQ(::pipe2(pipe_fds, O_CLOEXEC), 0);
  std::fflush(stdout);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0) << errno_message("fork");
  if (child == 0) {
    ::close(pipe_fds[0]);
    ::_exit(run_facet_until_sigterm(pipe_fds[1]));
  }
  ::close(pipe_fds[1]);
  UniqueFd ready(pipe_fds[0]);
  pollfd readable{ready.get(), POLLIN, 0};
  const bool running = ::poll(&readable, 1, 4 * kWaitMs) == 1;
  std::uint16_t width = 0;
  const std::uint32_t shown = crtc_framebuffer(*card, &width);
  const ConsoleModes during = console_modes(vt_);
  ::kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(running) << "the facet program drew no 10 frames";
  EXPECT_NE(shown, a->framebuffer()) << "the facet program's frames were on the CRTC";
  EXPECT_EQ(width, 640);
  EXPECT_EQ(during.kd, KD_GRAPHICS);
  ASSERT_TRUE(WIFEXITED(status)) << "the facet program did not exit by itself: status " << status;
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10 events, 11 display, 12 VT, 13 the loop failed, 14 not a SIGTERM quit";
  std::uint16_t width_after = 0;
  EXPECT_EQ(crtc_framebuffer(*card, &width_after), a->framebuffer()) << "framebuffer A is back on the CRTC";
  EXPECT_EQ(width_after, 800) << "and its mode";
  EXPECT_EQ(console_modes(vt_).kd, KD_TEXT) << "the console is back in text mode";
}

}  // namespace
}  // namespace facet::board
