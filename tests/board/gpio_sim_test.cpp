// GPIO conformance on gpio-sim through libgpiod (the v1.6 API of Debian 12): a
// simulated chip with named lines, set up through configfs; a line pulled from
// the simulator's side arrives as an edge event with its timestamp, and an
// output line driven through libgpiod reads back on the simulator's side.
#include "tests/board/gpio_sim_chip.h"

#include "tests/board/board_device.h"

#include <gpiod.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <ctime>
#include <memory>
#include <string>

namespace facet::board {
namespace {

constexpr const char* kConsumer = "facet-board-tests";
constexpr unsigned int kButton = 0, kLed = 1;

struct ChipCloser {
  void operator()(gpiod_chip* chip) const { gpiod_chip_close(chip); }
};
using Chip = std::unique_ptr<gpiod_chip, ChipCloser>;

std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return std::int64_t{now.tv_sec} * 1000000000 + now.tv_nsec;
}

class GpioSim : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_ = std::make_unique<GpioSimChip>("facet-board", "facet-board-sim",
                                         std::vector<std::string>{"button", "led", "spare2", "spare3"});
    FACET_REQUIRE_DEVICE(sim_->error().empty(), "gpio-sim: " + sim_->error());
    chip_.reset(gpiod_chip_open_by_name(sim_->chip_name().c_str()));
    ASSERT_TRUE(chip_) << errno_message("gpiod_chip_open_by_name " + sim_->chip_name());
  }

  // The line called `name`, found by its name on the simulated chip.
  gpiod_line* line(const char* name) {
    gpiod_line* found = gpiod_chip_find_line(chip_.get(), name);
    EXPECT_NE(found, nullptr) << "no line named " << name << " on " << sim_->chip_name();
    return found;
  }

  // Pulls the button from outside and expects that edge within a second, its
  // timestamp (CLOCK_MONOTONIC) between the pull and the read.
  void expect_edge(gpiod_line* button, const char* pull, int edge) {
    const std::int64_t before = monotonic_ns();
    ASSERT_EQ(sim_->pull(kButton, pull), "");
    const timespec timeout{1, 0};
    ASSERT_EQ(gpiod_line_event_wait(button, &timeout), 1)
        << "no edge event on " << sim_->chip_name() << " line button after " << pull;
    gpiod_line_event event{};
    ASSERT_EQ(gpiod_line_event_read(button, &event), 0) << errno_message("gpiod_line_event_read");
    const std::int64_t after = monotonic_ns();
    EXPECT_EQ(event.event_type, edge) << "after " << pull;
    const std::int64_t stamp = std::int64_t{event.ts.tv_sec} * 1000000000 + event.ts.tv_nsec;
    EXPECT_GE(stamp, before) << "the event's timestamp is before the " << pull;
    EXPECT_LE(stamp, after) << "the event's timestamp is after it was read";
  }

  std::unique_ptr<GpioSimChip> sim_;
  Chip chip_;
};

TEST_F(GpioSim, ChipHasItsLabelAndNamedLines) {
  EXPECT_STREQ(gpiod_chip_label(chip_.get()), "facet-board-sim");
  EXPECT_EQ(gpiod_chip_num_lines(chip_.get()), 4u);
  gpiod_line* button = line("button");
  gpiod_line* led = line("led");
  ASSERT_TRUE(button && led);
  EXPECT_EQ(gpiod_line_offset(button), kButton);
  EXPECT_EQ(gpiod_line_offset(led), kLed);
}

TEST_F(GpioSim, PulledLineArrivesAsTimestampedEdgeEvents) {
  gpiod_line* button = line("button");
  ASSERT_NE(button, nullptr);
  ASSERT_EQ(sim_->pull(kButton, "pull-down"), "");
  ASSERT_EQ(gpiod_line_request_both_edges_events(button, kConsumer), 0)
      << errno_message("request line button of " + sim_->chip_name() + " for edge events");
  EXPECT_EQ(gpiod_line_get_value(button), 0);
  expect_edge(button, "pull-up", GPIOD_LINE_EVENT_RISING_EDGE);
  EXPECT_EQ(gpiod_line_get_value(button), 1);
  expect_edge(button, "pull-down", GPIOD_LINE_EVENT_FALLING_EDGE);
  EXPECT_EQ(gpiod_line_get_value(button), 0);
  gpiod_line_release(button);
}

TEST_F(GpioSim, DrivenOutputReadsBackOnTheSimulatorSide) {
  gpiod_line* led = line("led");
  ASSERT_NE(led, nullptr);
  ASSERT_EQ(gpiod_line_request_output(led, kConsumer, 0), 0)
      << errno_message("request line led of " + sim_->chip_name() + " as an output");
  EXPECT_EQ(sim_->value(kLed), "0");
  ASSERT_EQ(gpiod_line_set_value(led, 1), 0) << errno_message("gpiod_line_set_value led 1");
  EXPECT_EQ(sim_->value(kLed), "1");
  ASSERT_EQ(gpiod_line_set_value(led, 0), 0) << errno_message("gpiod_line_set_value led 0");
  EXPECT_EQ(sim_->value(kLed), "0");
  gpiod_line_release(led);
}

}  // namespace
}  // namespace facet::board
