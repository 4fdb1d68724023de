// facet's GPIO input (backends/gpio, docs/GPIO.md) on gpio-sim, through both
// of its implementations (the uAPI v2 and libgpiod 1.6; chosen here at run
// time): a button to ground whose pull-up comes from the configuration's bias,
// bouncing faster than its debounce period, as one press and one release; a
// quadrature encoder driven from the simulator's side both ways and at speed;
// LEDs read back on the simulator's side and put back when facet lets them go;
// the chip removed through configfs and set up again while the loop runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "backends/gpio/gpio_input.h"
#include "backends/loop/event_loop.h"
#include "runtime/loop/clock.h"
#include "tests/board/board_device.h"
#include "tests/board/gpio_sim_chip.h"

namespace facet::board {
namespace {

using gpio::GpioApi;

constexpr const char* kLabel = "facet-gpio-input-sim";
constexpr unsigned int kButton = 0, kEncoderA = 1, kEncoderB = 2, kLed = 3, kBacklight = 4;
constexpr std::int64_t kMs = 1000000;
constexpr std::int32_t kDebounceMs = 40;

void keep_log(config::LogLevel, const std::string& message, void* user) {
  static_cast<std::vector<std::string>*>(user)->push_back(message);
}

config::GpioLine line_of(config::GpioRole role, std::vector<std::string> names) {
  config::GpioLine line;
  line.role = role;
  line.chip = kLabel;
  for (std::string& name : names) line.lines.push_back({std::move(name), -1});
  return line;
}

std::vector<config::GpioLine> board_lines() {
  config::GpioLine button = line_of(config::GpioRole::key, {"button"});
  button.action = "select";
  button.active_low = true;
  button.bias = config::GpioBias::pull_up;  // on gpio-sim this sets the simulated pull
  button.debounce_ms = kDebounceMs;
  config::GpioLine encoder = line_of(config::GpioRole::encoder, {"enc-a", "enc-b"});
  encoder.action = "scroll";
  config::GpioLine led = line_of(config::GpioRole::led, {"led"});
  led.name = "status";
  config::GpioLine backlight = line_of(config::GpioRole::led, {"backlight"});
  backlight.name = "backlight";
  return {button, encoder, led, backlight};
}

std::string api_name(const ::testing::TestParamInfo<GpioApi>& info) { return gpio::gpio_api_name(info.param); }

class GpioInputSim : public ::testing::TestWithParam<GpioApi> {
 protected:
  void SetUp() override {
    FACET_REQUIRE_DEVICE(gpio::gpio_api_built(GetParam()),
                         std::string("facet::gpio built without ") + gpio::gpio_api_name(GetParam()));
    make_chip();
    FACET_REQUIRE_DEVICE(sim_->error().empty(), "gpio-sim: " + sim_->error());
    auto loop = loop::EventLoop::create({.quit_on_signals = false});
    ASSERT_TRUE(loop) << loop.error().message;
    loop_ = std::move(*loop);
    ASSERT_EQ(sim_->pull(kLed, "pull-up"), "");  // the LED line as facet finds it: high
  }

  void make_chip() {
    sim_ = std::make_unique<GpioSimChip>("facet-gpio-input", kLabel,
                                         std::vector<std::string>{"button", "enc-a", "enc-b", "led", "backlight"});
  }

  void start() {
    gpio::GpioInputDesc desc;
    desc.api = GetParam();
    desc.actions = &actions_;
    desc.queue = &queue_;
    desc.events = loop_.get();
    desc.consumer = "facet-board-tests";
    desc.log = keep_log;
    desc.log_user = &log_;
    auto input = gpio::GpioInput::create(board_lines(), desc);
    ASSERT_TRUE(input) << input.error().message;
    input_ = std::move(*input);
    ASSERT_EQ(input_->chips_ready(), 1u) << (log_.empty() ? "" : log_.back());
  }

  // Runs the loop for `ms` (at least one wait, which with 0 only runs what
  // is ready), or until `done` says so.
  template <class Done>
  void pump(std::int64_t ms, Done done) {
    const std::int64_t end = clock_.now_ns() + ms * kMs;
    do {
      auto woke = loop_->wait_until(std::min(end, clock_.now_ns() + 10 * kMs));
      ASSERT_TRUE(woke) << woke.error().message;
    } while (!done() && clock_.now_ns() < end);
  }
  void pump(std::int64_t ms) {
    pump(ms, [] { return false; });
  }

  std::vector<input::InputEvent> drain() {
    std::vector<input::InputEvent> events;
    input::InputEvent event;
    while (queue_.pop(event)) events.push_back(event);
    return events;
  }

  // Pulls the button from the simulator's side five times in a row (far
  // faster than the debounce period), ending at `last`.
  void bounce(const char* last) {
    const std::string other = std::string(last) == "pull-up" ? "pull-down" : "pull-up";
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(sim_->pull(kButton, last), "");
      ASSERT_EQ(sim_->pull(kButton, other), "");
    }
    ASSERT_EQ(sim_->pull(kButton, last), "");
  }

  void expect_key(const input::InputEvent& event, std::int32_t value) {
    EXPECT_EQ(event.kind, input::EventKind::key);
    EXPECT_EQ(event.source, input::SourceKind::gpio);
    EXPECT_EQ(event.code, 0);
    EXPECT_EQ(event.action, *actions_.find("select"));
    EXPECT_EQ(event.value, value);
  }

  struct Detents {
    std::int32_t clockwise = 0, anticlockwise = 0;
  };

  // Turns the encoder `cycles` full Gray cycles from the simulator's side.
  // At speed the loop reads after every two cycles (the kernel keeps 16
  // events a line: gpiolib-cdev.c); edge by edge the loop runs 20 ms after each.
  // Returns the detents counted each way.
  Detents turn(int cycles, bool clockwise, bool at_speed) {
    const unsigned int first = clockwise ? kEncoderA : kEncoderB, second = clockwise ? kEncoderB : kEncoderA;
    Detents detents;
    const auto count = [&] {
      for (const input::InputEvent& event : drain()) {
        EXPECT_EQ(event.kind, input::EventKind::rotary);
        EXPECT_EQ(event.source, input::SourceKind::gpio);
        EXPECT_EQ(event.action, *actions_.find("scroll"));
        (event.value > 0 ? detents.clockwise : detents.anticlockwise) += std::abs(event.value);
      }
      return (clockwise ? detents.clockwise : detents.anticlockwise) == cycles;
    };
    for (int cycle = 0; cycle < cycles; ++cycle) {
      for (const auto& [line, pull] : {std::pair{first, "pull-up"}, std::pair{second, "pull-up"},
                                       std::pair{first, "pull-down"}, std::pair{second, "pull-down"}}) {
        EXPECT_EQ(sim_->pull(line, pull), "");
        if (!at_speed) pump(20);
      }
      if (at_speed && cycle % 2 == 1) pump(0);
    }
    pump(300, count);
    return detents;
  }

  loop::SteadyClock clock_;
  std::unique_ptr<GpioSimChip> sim_;
  std::unique_ptr<loop::EventLoop> loop_;
  input::ActionMap actions_;
  input::InputQueue queue_{256};
  std::vector<std::string> log_;
  std::unique_ptr<gpio::GpioInput> input_;
};

TEST_P(GpioInputSim, BouncingButtonIsOnePressAndOneRelease) {
  start();
  // The configuration's pull-up is the simulator's pull now: the button is up.
  EXPECT_EQ(sim_->value(kButton), "1");
  pump(2 * kDebounceMs);
  EXPECT_TRUE(drain().empty());

  bounce("pull-down");
  pump(5 * kDebounceMs);
  const auto press = drain();
  ASSERT_EQ(press.size(), 1u) << "events after a bouncing press";
  expect_key(press[0], 1);

  bounce("pull-up");
  pump(5 * kDebounceMs);
  const auto release = drain();
  ASSERT_EQ(release.size(), 1u) << "events after a bouncing release";
  expect_key(release[0], 0);
  EXPECT_GE(release[0].time_ns, press[0].time_ns);
}

TEST_P(GpioInputSim, EncoderTurnedEdgeByEdgeCountsEveryDetent) {
  start();
  const Detents forward = turn(4, true, false);
  EXPECT_EQ(forward.clockwise, 4);
  EXPECT_EQ(forward.anticlockwise, 0);
  const Detents back = turn(4, false, false);
  EXPECT_EQ(back.clockwise, 0);
  EXPECT_EQ(back.anticlockwise, 4);
}

// At speed the uAPI v2's one queue keeps the two lines' edges in order: every
// detent counts. libgpiod 1.6 reads each line's queue on its own
// (docs/GPIO.md): detents may be lost, but never more counted than turned, and
// the turn's own way wins.
TEST_P(GpioInputSim, EncoderTurnsBothWaysAtSpeed) {
  start();
  for (bool clockwise : {true, false}) {
    const Detents detents = turn(24, clockwise, true);
    const std::int32_t with = clockwise ? detents.clockwise : detents.anticlockwise;
    const std::int32_t against = clockwise ? detents.anticlockwise : detents.clockwise;
    std::printf("encoder at speed, %s, %s: %d of 24 detents, %d the other way\n", gpio::gpio_api_name(GetParam()),
                clockwise ? "clockwise" : "anticlockwise", with, against);
    if (GetParam() == GpioApi::uapi2) {
      EXPECT_EQ(with, 24);
      EXPECT_EQ(against, 0);
    } else {
      EXPECT_LE(with, 24);
      EXPECT_GT(with, against);
    }
  }
}

TEST_P(GpioInputSim, LedsReadBackAndArePutBack) {
  ASSERT_EQ(sim_->pull(kBacklight, "pull-down"), "");
  start();
  // Found high and low, and kept so.
  EXPECT_EQ(sim_->value(kLed), "1");
  EXPECT_EQ(sim_->value(kBacklight), "0");
  ASSERT_TRUE(input_->set_output("status", false).ok());
  ASSERT_TRUE(input_->set_output("backlight", true).ok());
  EXPECT_EQ(sim_->value(kLed), "0");
  EXPECT_EQ(sim_->value(kBacklight), "1");
  ASSERT_TRUE(input_->set_output("status", true).ok());
  EXPECT_EQ(sim_->value(kLed), "1");
  ASSERT_TRUE(input_->set_output("status", false).ok());
  EXPECT_EQ(sim_->value(kLed), "0");
  input_.reset();
  EXPECT_EQ(sim_->value(kLed), "1");
  EXPECT_EQ(sim_->value(kBacklight), "0");
}

TEST_P(GpioInputSim, ChipRemovedAndSetUpAgainWhileTheLoopRuns) {
  start();
  bounce("pull-down");
  pump(5 * kDebounceMs);
  const auto press = drain();
  ASSERT_EQ(press.size(), 1u);
  expect_key(press[0], 1);
  log_.clear();

  sim_.reset();
  pump(2000, [&] { return input_->chips_ready() == 0; });
  ASSERT_EQ(input_->chips_ready(), 0u) << "the chip's removal was not seen";
  ASSERT_FALSE(log_.empty());
  EXPECT_NE(log_.front().find(kLabel), std::string::npos) << log_.front();
  // The key that was down is released when its chip goes.
  const auto released = drain();
  ASSERT_EQ(released.size(), 1u);
  expect_key(released[0], 0);
  EXPECT_EQ(input_->set_output("status", true).code(), ErrorCode::device_unavailable);

  make_chip();
  ASSERT_EQ(sim_->error(), "");
  pump(2000, [&] { return input_->chips_ready() == 1; });
  ASSERT_EQ(input_->chips_ready(), 1u) << "the chip set up again was not requested again";
  // The LED took the value set while the chip was away.
  EXPECT_EQ(sim_->value(kLed), "1");
  bounce("pull-down");
  pump(5 * kDebounceMs);
  const auto again = drain();
  ASSERT_EQ(again.size(), 1u);
  expect_key(again[0], 1);
}

INSTANTIATE_TEST_SUITE_P(Api, GpioInputSim, ::testing::Values(GpioApi::uapi2, GpioApi::libgpiod), api_name);

}  // namespace
}  // namespace facet::board
