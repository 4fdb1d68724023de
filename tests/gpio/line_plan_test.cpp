// gpio.lines to line requests (backends/gpio/line_plan.h): grouping by chip,
// each role's settings, names resolved through the chip, and the errors that
// name the entry.
#include "backends/gpio/line_plan.h"

#include <gtest/gtest.h>

#include <map>

namespace facet::gpio {
namespace {

config::GpioLine key(std::string chip, config::GpioLineRef ref, std::string action) {
  config::GpioLine line;
  line.role = config::GpioRole::key;
  line.chip = std::move(chip);
  line.lines = {std::move(ref)};
  line.action = std::move(action);
  return line;
}

config::GpioLineRef named(std::string name) { return {std::move(name), -1}; }
config::GpioLineRef at(std::int32_t offset) { return {"", offset}; }

// A chip whose lines are named as in `names` (offset -> name).
FindLine chip_with(std::map<std::string, std::uint32_t> names) {
  return [names](std::string_view name) -> Result<std::uint32_t> {
    auto found = names.find(std::string(name));
    if (found == names.end()) return make_error(ErrorCode::file_not_found, "no line named " + std::string(name));
    return found->second;
  };
}

TEST(LinePlan, GroupsLinesByChipInOrder) {
  const std::vector<config::GpioLine> lines = {key("gpiochip1", at(1), "a"), key("sim", at(2), "b"),
                                               key("gpiochip1", at(3), "c")};
  const auto chips = group_by_chip(lines);
  ASSERT_EQ(chips.size(), 2u);
  EXPECT_EQ(chips[0].chip, "gpiochip1");
  EXPECT_EQ(chips[0].config_indices, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(chips[1].chip, "sim");
  EXPECT_EQ(chips[1].config_indices, (std::vector<std::size_t>{1}));
}

TEST(LinePlan, SettingsFollowTheRole) {
  config::GpioLine button = key("c", at(0), "select");
  button.active_low = true;
  button.bias = config::GpioBias::pull_up;
  button.debounce_ms = 15;
  const LineSettings input = settings_of(button);
  EXPECT_EQ(input.direction, LineDirection::input);
  EXPECT_TRUE(input.edge_events);
  EXPECT_TRUE(input.active_low);
  EXPECT_EQ(input.bias, LineBias::pull_up);
  EXPECT_EQ(input.debounce_us, 15000u);

  config::GpioLine led = button;
  led.role = config::GpioRole::led;
  led.bias = config::GpioBias::disable;
  const LineSettings output = settings_of(led);
  EXPECT_EQ(output.direction, LineDirection::output);
  EXPECT_FALSE(output.edge_events);
  EXPECT_EQ(output.bias, LineBias::disabled);
  EXPECT_EQ(output.debounce_us, 0u);
}

TEST(LinePlan, ResolvesNamesAndOffsetsIntoOneRequest) {
  config::GpioLine encoder;
  encoder.role = config::GpioRole::encoder;
  encoder.chip = "sim";
  encoder.lines = {named("enc-a"), named("enc-b")};
  config::GpioLine led;
  led.role = config::GpioRole::led;
  led.chip = "sim";
  led.lines = {at(7)};
  led.name = "power";
  const std::vector<config::GpioLine> lines = {key("sim", named("button"), "select"), encoder, led};
  const auto chips = group_by_chip(lines);
  auto plan = plan_chip(lines, chips[0], 8, chip_with({{"button", 0}, {"enc-a", 4}, {"enc-b", 5}}), "tests");
  ASSERT_TRUE(plan) << plan.error().message;
  EXPECT_EQ(plan->request.consumer, "tests");
  ASSERT_EQ(plan->request.lines.size(), 4u);
  EXPECT_EQ(plan->request.lines[0].offset, 0u);
  EXPECT_EQ(plan->request.lines[1].offset, 4u);
  EXPECT_EQ(plan->request.lines[2].offset, 5u);
  EXPECT_EQ(plan->request.lines[3].offset, 7u);
  EXPECT_EQ(plan->request.lines[3].settings.direction, LineDirection::output);
  ASSERT_EQ(plan->lines.size(), 3u);
  EXPECT_EQ(plan->lines[1].config_index, 1u);
  EXPECT_EQ(plan->lines[1].count, 2u);
  EXPECT_EQ(plan->lines[1].offsets[0], 4u);
  EXPECT_EQ(plan->lines[1].offsets[1], 5u);
}

Error plan_error(const std::vector<config::GpioLine>& lines) {
  auto plan = plan_chip(lines, group_by_chip(lines)[0], 8, chip_with({{"button", 0}}), "tests");
  EXPECT_FALSE(plan);
  return plan ? Error{} : plan.error();
}

TEST(LinePlan, RefusesWhatTheChipCannotGive) {
  const Error missing = plan_error({key("sim", named("nope"), "a")});
  EXPECT_EQ(missing.code, ErrorCode::file_not_found);
  EXPECT_EQ(missing.message, "gpio.lines/0 (sim): no line named nope");

  const Error past = plan_error({key("sim", at(8), "a")});
  EXPECT_EQ(past.code, ErrorCode::out_of_range);
  EXPECT_EQ(past.message, "gpio.lines/0 (sim): line 8 (the chip has 8 lines)");

  const Error twice = plan_error({key("sim", at(0), "a"), key("sim", named("button"), "b")});
  EXPECT_EQ(twice.code, ErrorCode::invalid_argument);
  EXPECT_EQ(twice.message, "gpio.lines/1 (sim): line 0 of sim is used twice");

  config::GpioLine led = key("sim", at(3), "");
  led.role = config::GpioRole::led;
  const Error unnamed = plan_error({led});
  EXPECT_EQ(unnamed.code, ErrorCode::invalid_argument);
  EXPECT_NE(unnamed.message.find("a LED needs the \"name\""), std::string::npos) << unnamed.message;

  config::GpioLine encoder = key("sim", at(1), "scroll");
  encoder.role = config::GpioRole::encoder;
  EXPECT_EQ(plan_error({encoder}).message, "gpio.lines/0 (sim): an encoder takes two lines, got 1");
}

}  // namespace
}  // namespace facet::gpio
