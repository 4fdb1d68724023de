// facet's evdev input (backends/input/evdev_input.h) on the board's uinput
// devices, through the real poll() loop: a multitouch screen's touches in
// logical pixels, turned with the display; udev's calibration property read
// from a database written for the node; a rotary knob's detents; a SYN_DROPPED
// overflow that leaves no touch down; hotplug (a device made and destroyed
// while the loop runs, its touch cancelled); and a node this user may not
// open (the guest runs as root: a child drops to nobody) named with its
// group, the program going on. Counts and order, never speed.
#include <linux/input.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "backends/input/evdev_input.h"
#include "backends/loop/event_loop.h"
#include "runtime/input/input_queue.h"
#include "tests/board/uinput_device.h"
#include "tests/evdev/log_lines.h"

namespace facet::board {
namespace {

using input::EventKind;
using input::InputEvent;
constexpr std::int32_t px = input::touch_subpixels;

using evdev::test::LogLines;

void send(libevdev_uinput& device, unsigned int type, unsigned int code, int value) {
  ASSERT_EQ(libevdev_uinput_write_event(&device, type, code, value), 0);
}

// A finger's frame: its slot's events and SYN_REPORT.
void finger(libevdev_uinput& device, int slot, int tracking_id, int x, int y) {
  ASSERT_TRUE(write_touch(device, slot, tracking_id, x, y));
  send(device, EV_SYN, SYN_REPORT, 0);
}

class EvdevBoard : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loop = loop::EventLoop::create({.quit_on_signals = false});
    ASSERT_TRUE(loop) << loop.error().message;
    loop_ = std::move(*loop);
  }
  // An 800 x 480 display's input, of `devices` alone (empty: every device, hotplug).
  evdev::EvdevInputDesc desc(std::vector<std::string> devices = {}) {
    evdev::EvdevInputDesc desc;
    desc.devices = std::move(devices);
    desc.touch.logical_width = 800;
    desc.touch.logical_height = 480;
    desc.log = log_.sink();
    return desc;
  }
  // Runs the loop until `count` events are queued or a second passes.
  std::vector<InputEvent> collect(std::size_t count) {
    std::vector<InputEvent> events;
    for (int i = 0; i < 100 && events.size() < count; ++i) {
      EXPECT_TRUE(loop_->wait_until(evdev::monotonic_now_ns() + 10'000'000));
      for (InputEvent event; queue_.pop(event);) events.push_back(event);
    }
    return events;
  }
  // Runs the loop until `done` holds or two seconds pass.
  template <class Done>
  bool run_until(Done done) {
    for (int i = 0; i < 200 && !done(); ++i) EXPECT_TRUE(loop_->wait_until(evdev::monotonic_now_ns() + 10'000'000));
    return done();
  }
  std::unique_ptr<loop::EventLoop> loop_;
  input::InputQueue queue_{256};
  LogLines log_;
};

struct Made {
  Uinput device;
  std::string node;
};

Made make(const libevdev& description) {
  std::string error;
  Made made{create_uinput(description, error), {}};
  if (made.device) made.node = libevdev_uinput_get_devnode(made.device.get());
  return made;
}

TEST_F(EvdevBoard, TouchesArriveInLogicalPixelsAndFollowTheRotation) {
  const Evdev description = touchscreen_description();
  Made screen = make(*description);
  FACET_REQUIRE_DEVICE(screen.device != nullptr, "/dev/uinput: no multitouch device");
  // Listed twice, by its node and by a link to it (as by-path names are): opened once.
  const std::string link = (std::filesystem::temp_directory_path() / "facet-touchscreen-event").string();
  std::filesystem::remove(link);
  std::filesystem::create_symlink(screen.node, link);
  evdev::EvdevInputDesc wanted = desc({screen.node, link});
  wanted.hotplug = false;
  auto input = evdev::EvdevInput::create(wanted, *loop_, queue_);
  std::filesystem::remove(link);
  ASSERT_TRUE(input);
  ASSERT_EQ((*input)->open_count(), 1u) << log_.all();
  EXPECT_TRUE(log_.has("'facet board touchscreen', touchscreen, MT protocol B, 10 slots")) << log_.all();
  EXPECT_TRUE(log_.has("calibration none (no udev database in /run/udev/data")) << log_.all();  // no udev here

  finger(*screen.device, 0, 10, 120, 200);
  finger(*screen.device, 1, 11, 300, 400);
  finger(*screen.device, 1, 11, 310, 400);
  finger(*screen.device, 0, -1, 0, 0);
  finger(*screen.device, 1, -1, 0, 0);
  const auto events = collect(5);
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[0].kind, EventKind::touch_down);
  EXPECT_EQ(events[0].slot, 0);
  EXPECT_EQ(events[0].x, 120 * px);
  EXPECT_EQ(events[0].y, 200 * px);
  EXPECT_EQ(events[2].kind, EventKind::touch_move);
  EXPECT_EQ(events[2].x, 310 * px);
  EXPECT_EQ(events[3].kind, EventKind::touch_up);
  EXPECT_EQ(events[4].kind, EventKind::touch_up);
  EXPECT_GT(events[0].time_ns, 0);
  EXPECT_LE(events[0].time_ns, evdev::monotonic_now_ns());  // CLOCK_MONOTONIC stamps

  // The display turns 90 degrees: a 480 x 800 logical image, (x, y) on the panel at (y, 800 - x).
  ASSERT_TRUE((*input)->set_touch_target({Rotation::cw90, true, 480, 800, std::nullopt}));
  finger(*screen.device, 0, 12, 120, 200);
  finger(*screen.device, 0, -1, 0, 0);
  const auto turned = collect(2);
  ASSERT_EQ(turned.size(), 2u);
  EXPECT_EQ(turned[0].x, 200 * px);
  EXPECT_EQ(turned[0].y, (800 - 120) * px);
}

TEST_F(EvdevBoard, UdevsCalibrationPropertyIsReadWhereItsDatabaseIs) {
  const Evdev description = touchscreen_description();
  Made screen = make(*description);
  FACET_REQUIRE_DEVICE(screen.device != nullptr, "/dev/uinput: no multitouch device");
  struct stat node {};
  ASSERT_EQ(::stat(screen.node.c_str(), &node), 0);
  const auto folder = std::filesystem::temp_directory_path() / "facet-udev-data";
  std::filesystem::create_directories(folder);
  // Mirrored in x: x' = 1 - x.
  std::ofstream(evdev::udev_database_path(folder.string(), major(node.st_rdev), minor(node.st_rdev)))
      << "E:ID_INPUT=1\nE:LIBINPUT_CALIBRATION_MATRIX=-1 0 1 0 1 0\n";
  evdev::EvdevInputDesc wanted = desc({screen.node});
  wanted.udev_data_dir = folder.string();
  auto input = evdev::EvdevInput::create(wanted, *loop_, queue_);
  std::filesystem::remove_all(folder);
  ASSERT_TRUE(input);
  EXPECT_TRUE(log_.has("calibration udev's LIBINPUT_CALIBRATION_MATRIX")) << log_.all();
  finger(*screen.device, 0, 20, 120, 200);
  const auto events = collect(1);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].x, (800 - 120) * px);
  EXPECT_EQ(events[0].y, 200 * px);
}

TEST_F(EvdevBoard, ARotaryKnobGivesDetentsAndItsButtonAKey) {
  const Evdev description = rotary_description();
  Made knob = make(*description);
  FACET_REQUIRE_DEVICE(knob.device != nullptr, "/dev/uinput: no rotary device");
  evdev::EvdevInputDesc wanted = desc({knob.node});
  wanted.grab = true;  // input.grab: EVIOCGRAB
  auto input = evdev::EvdevInput::create(wanted, *loop_, queue_);
  ASSERT_TRUE(input);
  EXPECT_TRUE(log_.has("'facet board knob', rotary, grabbed")) << log_.all();
  for (const int detents : {1, 1, -3}) {
    send(*knob.device, EV_REL, REL_DIAL, detents);
    send(*knob.device, EV_SYN, SYN_REPORT, 0);
  }
  send(*knob.device, EV_KEY, KEY_ENTER, 1);
  send(*knob.device, EV_SYN, SYN_REPORT, 0);
  const auto events = collect(4);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].kind, EventKind::rotary);
  EXPECT_EQ(events[0].code, REL_DIAL);
  EXPECT_EQ(events[1].value, 1);
  EXPECT_EQ(events[2].value, -3);
  EXPECT_EQ(events[3].kind, EventKind::key);
  EXPECT_EQ(events[3].code, KEY_ENTER);
}

// More frames than evdev's client buffer holds, unread: the kernel drops
// them with SYN_DROPPED; libevdev's resync finds the finger lifted, and the
// contact the queue had heard of ends with touch_cancel.
TEST_F(EvdevBoard, AnOverflowResyncsAndLeavesNoTouchDown) {
  const Evdev description = touchscreen_description();
  Made screen = make(*description);
  FACET_REQUIRE_DEVICE(screen.device != nullptr, "/dev/uinput: no multitouch device");
  auto input = evdev::EvdevInput::create(desc({screen.node}), *loop_, queue_);
  ASSERT_TRUE(input);
  finger(*screen.device, 0, 30, 10, 10);
  const auto down = collect(1);
  ASSERT_EQ(down.size(), 1u);
  EXPECT_EQ(down[0].kind, EventKind::touch_down);
  for (int i = 0; i < 3000; ++i) finger(*screen.device, 0, 30, i % 800, i % 480);
  finger(*screen.device, 0, -1, 0, 0);
  std::vector<InputEvent> events;
  ASSERT_TRUE(run_until([&] {
    for (InputEvent event; queue_.pop(event);) events.push_back(event);
    (*input)->flush_pending();
    return !events.empty() && events.back().kind == EventKind::touch_cancel;
  })) << events.size()
      << " events, the last " << (events.empty() ? "none" : input::event_kind_name(events.back().kind));
  // Between the down and the cancel only moves of the same contact.
  for (std::size_t i = 0; i + 1 < events.size(); ++i) EXPECT_EQ(events[i].kind, EventKind::touch_move);
  EXPECT_LT(events.size(), 3000u);  // the frames the kernel dropped never show
}

TEST_F(EvdevBoard, HotplugOpensAndEndsDevicesWhileTheLoopRuns) {
  auto input = evdev::EvdevInput::create(desc(), *loop_, queue_);
  ASSERT_TRUE(input);
  ASSERT_TRUE((*input)->hotplug_active()) << log_.all();
  const auto has_screen = [&] {
    for (const auto& device : (*input)->devices())
      if (device.name == "facet board touchscreen") return true;
    return false;
  };
  ASSERT_FALSE(has_screen());
  const Evdev description = touchscreen_description();
  Made screen = make(*description);
  FACET_REQUIRE_DEVICE(screen.device != nullptr, "/dev/uinput: no multitouch device");
  ASSERT_TRUE(run_until(has_screen)) << log_.all();
  finger(*screen.device, 0, 40, 50, 60);
  const auto down = collect(1);
  ASSERT_EQ(down.size(), 1u);
  EXPECT_EQ(down[0].kind, EventKind::touch_down);

  screen.device.reset();  // unplugged mid-touch
  ASSERT_TRUE(run_until([&] { return !has_screen(); })) << log_.all();
  const auto ended = collect(1);
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].kind, EventKind::touch_cancel);
  EXPECT_EQ(ended[0].device, down[0].device);
  EXPECT_TRUE(log_.has(screen.node + ": removed") || log_.has(screen.node + ": node deleted")) << log_.all();

  // And again: the place it had is free for the next one.
  Made again = make(*description);
  ASSERT_TRUE(again.device != nullptr);
  ASSERT_TRUE(run_until(has_screen)) << log_.all();
}

// devtmpfs makes input nodes root's, 0600 (no udev to give them a group): a
// child that drops to nobody cannot open one, and must say so and go on.
TEST_F(EvdevBoard, ANodeThisUserMayNotOpenIsNamedAndTheProgramGoesOn) {
  const Evdev description = keys_description();
  Made keys = make(*description);
  FACET_REQUIRE_DEVICE(keys.device != nullptr, "/dev/uinput: no key device");
  ASSERT_EQ(::geteuid(), 0u) << "the board runs its tests as root";
  const pid_t child = ::fork();
  if (child == 0) {
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
    auto input = evdev::EvdevInput::create(desc({keys.node}), *loop_, queue_);
    if (!input || (*input)->open_count() != 0) ::_exit(4);
    const bool named = log_.has("cannot open " + keys.node + ": Permission denied") && log_.has("'root'");
    // Still running: the loop waits on as before.
    const bool runs = static_cast<bool>(loop_->wait_until(evdev::monotonic_now_ns() + 1'000'000));
    ::_exit(named && runs ? 0 : 2);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: could not drop root, 4: no pool or it opened, 2: no message or no loop";
}

}  // namespace
}  // namespace facet::board
