// Gestures end to end on the board: a uinput multitouch screen, facet's evdev
// input in the real poll() loop, the frame loop's input stage
// (runtime/loop/input_stage.h) recognising what the kernel delivered, on a
// display turned 90 degrees so that the touches follow the rotation. The
// 800x480 panel shows a 480x800 logical image: panel (x, y) is logical
// (y, 800 - x). Counts, signs and sizes, never speed.
#include <linux/input.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "backends/input/evdev_input.h"
#include "backends/loop/event_loop.h"
#include "runtime/input/input_queue.h"
#include "runtime/loop/input_stage.h"
#include "tests/board/uinput_device.h"

namespace facet::board {
namespace {

using input::Gesture;
using input::GestureKind;
using input::GesturePhase;
constexpr std::int32_t px = input::touch_subpixels;

class EvdevGestures : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loop = loop::EventLoop::create({.quit_on_signals = false});
    ASSERT_TRUE(loop) << loop.error().message;
    loop_ = std::move(*loop);
    loop::InputStageDesc desc;
    desc.queue = &queue_;
    auto stage = loop::InputStage::create(desc);
    ASSERT_TRUE(stage) << stage.error().message;
    stage_ = std::move(*stage);
    stage_->start(evdev::monotonic_now_ns());
  }

  bool open_screen() {
    std::string error;
    screen_ = create_uinput(*touchscreen_description(), error);
    if (!screen_) return false;
    evdev::EvdevInputDesc desc;
    desc.devices = {libevdev_uinput_get_devnode(screen_.get())};
    desc.hotplug = false;
    desc.touch = {Rotation::cw90, true, 480, 800, std::nullopt};
    auto input = evdev::EvdevInput::create(desc, *loop_, queue_);
    EXPECT_TRUE(input) << input.error().message;
    if (input) input_ = std::move(*input);
    return input_ != nullptr;
  }

  // A frame of the screen: the fingers given, each (slot, id, x, y); id -1 lifts.
  struct Finger {
    int slot, id, x, y;
  };
  void frame(std::initializer_list<Finger> fingers) {
    for (const Finger& f : fingers) ASSERT_TRUE(write_touch(*screen_, f.slot, f.id, f.x, f.y));
    ASSERT_EQ(libevdev_uinput_write_event(screen_.get(), EV_SYN, SYN_REPORT, 0), 0);
    pump();
  }

  // A few waits of the loop, each followed by the input stage's frame.
  void pump() {
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(loop_->wait_until(evdev::monotonic_now_ns() + 5'000'000));
      const loop::FrameInput& in = stage_->run(evdev::monotonic_now_ns());
      gestures_.insert(gestures_.end(), in.gestures.begin(), in.gestures.end());
    }
  }

  std::vector<Gesture> of(GestureKind kind) const {
    std::vector<Gesture> found;
    for (const Gesture& g : gestures_)
      if (g.kind == kind) found.push_back(g);
    return found;
  }

  std::unique_ptr<loop::EventLoop> loop_;
  input::InputQueue queue_{256};
  std::unique_ptr<loop::InputStage> stage_;
  Uinput screen_;
  std::unique_ptr<evdev::EvdevInput> input_;
  std::vector<Gesture> gestures_;
};

TEST_F(EvdevGestures, ADragAlongThePanelIsADragUpTheTurnedImage) {
  FACET_REQUIRE_DEVICE(open_screen(), "/dev/uinput: no multitouch device");
  // Panel x 100 -> 400 at y 240: logical (240, 700) -> (240, 400).
  frame({{0, 20, 100, 240}});
  for (int x = 130; x <= 400; x += 30) frame({{0, 20, x, 240}});
  frame({{0, -1, 0, 0}});
  const auto drags = of(GestureKind::drag);
  ASSERT_GE(drags.size(), 3u);
  EXPECT_EQ(drags.front().phase, GesturePhase::began);
  const Gesture& end = drags.back();
  EXPECT_EQ(end.phase, GesturePhase::ended);
  EXPECT_LE(std::abs(end.dx), px) << "a drag along the panel's x stays on the image's x";
  EXPECT_NEAR(end.dy, -300 * px, 2 * px);
  EXPECT_NEAR(end.x, 240 * px, 2 * px);
  EXPECT_NEAR(end.y, 400 * px, 2 * px);
}

TEST_F(EvdevGestures, TwoFingersSpreadApartPinchToTwiceTheScale) {
  FACET_REQUIRE_DEVICE(open_screen(), "/dev/uinput: no multitouch device");
  // 200 panel pixels apart, spread to 400, about the panel point (400, 240).
  frame({{0, 30, 300, 240}, {1, 31, 500, 240}});
  for (int d = 110; d <= 200; d += 10) frame({{0, 30, 400 - d, 240}, {1, 31, 400 + d, 240}});
  frame({{0, -1, 0, 0}, {1, -1, 0, 0}});
  const auto pinches = of(GestureKind::pinch);
  ASSERT_GE(pinches.size(), 2u);
  EXPECT_EQ(pinches.front().phase, GesturePhase::began);
  std::int32_t scale = 0;
  for (const Gesture& g : pinches)
    if (g.phase != GesturePhase::cancelled) scale = g.scale;
  EXPECT_NEAR(scale, 2 * input::scale_one, input::scale_one / 50);
  EXPECT_NEAR(pinches.back().x, 240 * px, 2 * px);  // the midpoint, turned
  EXPECT_NEAR(pinches.back().y, 400 * px, 2 * px);
}

}  // namespace
}  // namespace facet::board
