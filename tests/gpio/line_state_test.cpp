// A configured line's edges to input events (backends/gpio/line_state.h), on
// a fake request: keys as key events (SourceKind::gpio, code 0, the action,
// the chip as device), through the kernel's debounce or the software one;
// encoders as rotary events; a key that is down released when its chip goes.
#include "backends/gpio/line_state.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace facet::gpio {
namespace {

constexpr std::int64_t ns_per_ms = 1000000;

class FakeRequest final : public LineRequest {
 public:
  explicit FakeRequest(bool kernel_debounce) : kernel_debounce_(kernel_debounce) {}
  int fd() const override { return -1; }
  Result<std::size_t> read_edge_events(std::span<EdgeEvent>) override { return std::size_t{0}; }
  Result<bool> get_value(std::uint32_t offset) override { return values[offset]; }
  Status set_value(std::uint32_t offset, bool active) override {
    values[offset] = active;
    return {};
  }
  bool kernel_debounce() const override { return kernel_debounce_; }
  std::map<std::uint32_t, bool> values;

 private:
  bool kernel_debounce_;
};

config::GpioLine key_line(std::int32_t debounce_ms) {
  config::GpioLine line;
  line.lines = {{"", 5}};
  line.action = "select";
  line.debounce_ms = debounce_ms;
  return line;
}

EdgeEvent edge(std::int64_t time_ns, std::uint32_t offset, bool rising) {
  return {time_ns, offset, rising ? EdgeKind::rising : EdgeKind::falling};
}

std::vector<input::InputEvent> drain(input::InputQueue& queue) {
  std::vector<input::InputEvent> events;
  input::InputEvent event;
  while (queue.pop(event)) events.push_back(event);
  return events;
}

class LineStateTest : public ::testing::Test {
 protected:
  input::InputQueue queue_{32};
  EventTarget target_{&queue_, 3};
};

TEST_F(LineStateTest, KeyWithKernelDebounceGivesAKeyEventForEachChange) {
  LineState key(key_line(20), 7);
  key.set_planned({0, {5, 0}, 1});
  FakeRequest request(true);
  ASSERT_TRUE(key.start(request).ok());
  EXPECT_FALSE(key.software_debounce());
  key.edge(edge(10 * ns_per_ms, 5, true), 0, target_);
  key.edge(edge(11 * ns_per_ms, 5, true), 0, target_);  // the same level again: nothing
  key.edge(edge(90 * ns_per_ms, 5, false), 0, target_);
  const auto events = drain(queue_);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, input::EventKind::key);
  EXPECT_EQ(events[0].source, input::SourceKind::gpio);
  EXPECT_EQ(events[0].device, 3);
  EXPECT_EQ(events[0].code, 0);
  EXPECT_EQ(events[0].action, 7);
  EXPECT_EQ(events[0].value, 1);
  EXPECT_EQ(events[0].time_ns, 10 * ns_per_ms);
  EXPECT_EQ(events[1].value, 0);
  EXPECT_EQ(events[1].time_ns, 90 * ns_per_ms);
}

TEST_F(LineStateTest, KeyWithoutKernelDebounceDebouncesFromTimestamps) {
  LineState key(key_line(20), 7);
  key.set_planned({0, {5, 0}, 1});
  FakeRequest request(false);
  ASSERT_TRUE(key.start(request).ok());
  EXPECT_TRUE(key.software_debounce());
  // A press that bounces, then a release inside the period: the release waits for the timer.
  for (int i = 0; i < 5; ++i) key.edge(edge((10 + i) * ns_per_ms, 5, i % 2 == 0), 0, target_);
  key.edge(edge(20 * ns_per_ms, 5, false), 0, target_);
  ASSERT_EQ(drain(queue_).size(), 1u);
  ASSERT_TRUE(key.deadline().has_value());
  EXPECT_EQ(*key.deadline(), 30 * ns_per_ms);
  key.expire(30 * ns_per_ms, target_);
  const auto released = drain(queue_);
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].value, 0);
  EXPECT_EQ(released[0].time_ns, 20 * ns_per_ms);
  EXPECT_FALSE(key.deadline().has_value());
}

TEST_F(LineStateTest, KeyStartsAtTheLinesLevelAndIsReleasedWhenItsChipGoes) {
  LineState key(key_line(0), 2);
  key.set_planned({0, {5, 0}, 1});
  FakeRequest request(false);
  request.values[5] = true;  // held down when the lines were requested
  ASSERT_TRUE(key.start(request).ok());
  key.edge(edge(1 * ns_per_ms, 5, true), 0, target_);
  EXPECT_TRUE(queue_.empty());
  key.release(5 * ns_per_ms, target_);
  const auto events = drain(queue_);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].value, 0);
  EXPECT_EQ(events[0].time_ns, 5 * ns_per_ms);
  key.release(6 * ns_per_ms, target_);
  EXPECT_TRUE(queue_.empty());
}

TEST_F(LineStateTest, EncoderGivesRotaryEventsWithItsAction) {
  config::GpioLine line;
  line.role = config::GpioRole::encoder;
  line.lines = {{"", 1}, {"", 2}};
  line.step = config::GpioStep::half;
  LineState encoder(line, 4);
  encoder.set_planned({0, {1, 2}, 2});
  FakeRequest request(true);
  ASSERT_TRUE(encoder.start(request).ok());
  // Anticlockwise half a cycle: B leads.
  encoder.edge(edge(1, 2, true), 1, target_);
  encoder.edge(edge(2, 1, true), 0, target_);
  const auto events = drain(queue_);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, input::EventKind::rotary);
  EXPECT_EQ(events[0].source, input::SourceKind::gpio);
  EXPECT_EQ(events[0].action, 4);
  EXPECT_EQ(events[0].value, -1);
  EXPECT_EQ(events[0].time_ns, 2);
}

}  // namespace
}  // namespace facet::gpio
