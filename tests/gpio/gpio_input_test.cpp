// GpioInput (backends/gpio/gpio_input.h) on a host without GPIO chips, in the
// real poll() loop, through each implementation built: a missing chip is one warning and the program goes on; a
// gpiochip node appearing in the watched folder makes it look again; LEDs are
// known by name while their chip is away; actions are interned; a desc without
// its queue is refused.
#include "backends/gpio/gpio_input.h"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backends/loop/event_loop.h"
#include "runtime/loop/clock.h"

namespace facet::gpio {
namespace {

struct Logged {
  config::LogLevel level;
  std::string message;
};

void keep_log(config::LogLevel level, const std::string& message, void* user) {
  static_cast<std::vector<Logged>*>(user)->push_back({level, message});
}

class GpioInputHost : public ::testing::TestWithParam<GpioApi> {
 protected:
  void SetUp() override {
    if (!gpio_api_built(GetParam())) GTEST_SKIP() << gpio_api_name(GetParam()) << " is not built";
    char pattern[] = "/tmp/facet-gpio-dev-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dev_dir_ = pattern;
    auto loop = loop::EventLoop::create({.quit_on_signals = false});
    ASSERT_TRUE(loop) << loop.error().message;
    loop_ = std::move(*loop);
    chip_ = dev_dir_ + "/gpiochip7";
  }
  void TearDown() override {
    ::unlink(chip_.c_str());
    ::rmdir(dev_dir_.c_str());
  }

  GpioInputDesc desc() {
    GpioInputDesc d;
    d.api = GetParam();
    d.actions = &actions_;
    d.queue = &queue_;
    d.events = loop_.get();
    d.dev_dir = dev_dir_;
    d.log_level = config::LogLevel::debug;
    d.log = keep_log;
    d.log_user = &logged_;
    return d;
  }

  std::vector<config::GpioLine> lines() const {
    config::GpioLine button;
    button.chip = chip_;
    button.lines = {{"", 3}};
    button.action = "select";
    config::GpioLine led;
    led.role = config::GpioRole::led;
    led.chip = chip_;
    led.lines = {{"", 4}};
    led.name = "power";
    return {button, led};
  }

  std::string dev_dir_, chip_;
  std::unique_ptr<loop::EventLoop> loop_;
  input::ActionMap actions_;
  input::InputQueue queue_{16};
  std::vector<Logged> logged_;
};

TEST_P(GpioInputHost, MissingChipIsOneWarningAndTheProgramGoesOn) {
  auto input = GpioInput::create(lines(), desc());
  ASSERT_TRUE(input) << input.error().message;
  EXPECT_EQ((*input)->chip_count(), 1u);
  EXPECT_EQ((*input)->chips_ready(), 0u);
  ASSERT_EQ(logged_.size(), 1u);
  EXPECT_EQ(logged_[0].level, config::LogLevel::warn);
  EXPECT_NE(logged_[0].message.find(chip_), std::string::npos) << logged_[0].message;
  EXPECT_NE(logged_[0].message.find("its 2 lines are requested when it appears"), std::string::npos);
  EXPECT_TRUE(actions_.find("select").has_value());
  EXPECT_TRUE(queue_.empty());
}

TEST_P(GpioInputHost, NodeAppearingMakesItLookAgain) {
  auto input = GpioInput::create(lines(), desc());
  ASSERT_TRUE(input) << input.error().message;
  ASSERT_EQ(logged_.size(), 1u);
  // Not a GPIO chip: a plain file where the node would be. The watch sees it
  // come and the lookup runs again, which finds no chip there.
  const int fd = ::open(chip_.c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  ::close(fd);
  auto woke = loop_->wait_until(loop::SteadyClock().now_ns() + 2000000000);
  ASSERT_TRUE(woke) << woke.error().message;
  EXPECT_EQ(*woke, loop::Wake::events);
  ASSERT_EQ(logged_.size(), 2u);
  EXPECT_EQ(logged_[1].level, config::LogLevel::debug);
  EXPECT_NE(logged_[1].message.find("still waiting"), std::string::npos) << logged_[1].message;
  EXPECT_NE(logged_[1].message.find(chip_), std::string::npos) << logged_[1].message;
  EXPECT_EQ((*input)->chips_ready(), 0u);
}

TEST_P(GpioInputHost, LedsAreKnownByNameWhileTheirChipIsAway) {
  auto input = GpioInput::create(lines(), desc());
  ASSERT_TRUE(input) << input.error().message;
  const Status away = (*input)->set_output("power", true);
  EXPECT_EQ(away.code(), ErrorCode::device_unavailable);
  EXPECT_NE(away.message().find("set when it comes"), std::string::npos) << away.message();
  auto kept = (*input)->output("power");
  ASSERT_TRUE(kept);
  EXPECT_TRUE(*kept);
  EXPECT_EQ((*input)->set_output("nope", true).code(), ErrorCode::invalid_argument);
  EXPECT_EQ((*input)->output("nope").error().code, ErrorCode::invalid_argument);
}

TEST_P(GpioInputHost, RefusesADescWithoutItsQueue) {
  GpioInputDesc incomplete = desc();
  incomplete.queue = nullptr;
  auto input = GpioInput::create(lines(), incomplete);
  ASSERT_FALSE(input);
  EXPECT_EQ(input.error().code, ErrorCode::invalid_argument);
}

TEST_P(GpioInputHost, LogLevelOffHidesEverything) {
  GpioInputDesc quiet = desc();
  quiet.log_level = config::LogLevel::off;
  auto input = GpioInput::create(lines(), quiet);
  ASSERT_TRUE(input) << input.error().message;
  EXPECT_TRUE(logged_.empty());
}

std::string api_name(const ::testing::TestParamInfo<GpioApi>& info) { return gpio_api_name(info.param); }

INSTANTIATE_TEST_SUITE_P(Api, GpioInputHost, ::testing::Values(GpioApi::uapi2, GpioApi::libgpiod), api_name);

}  // namespace
}  // namespace facet::gpio
