// A LineRequestDesc to the uAPI v2's struct gpio_v2_line_request
// (backends/gpio/uapi2_request.h): the first line's flags for all, other
// flags, debounce periods and output values as attributes over line masks.
#include "backends/gpio/uapi2_request.h"

#include <gtest/gtest.h>

namespace facet::gpio {
namespace {

const ChipInfo chip{"/dev/gpiochip9", "gpiochip9", "sim", 16};

LineConfig input_line(std::uint32_t offset, std::uint32_t debounce_us) {
  LineSettings settings;
  settings.edge_events = true;
  settings.active_low = true;
  settings.bias = LineBias::pull_up;
  settings.debounce_us = debounce_us;
  return {offset, settings};
}

LineConfig output_line(std::uint32_t offset, bool value) {
  LineSettings settings;
  settings.direction = LineDirection::output;
  settings.output_value = value;
  return {offset, settings};
}

const gpio_v2_line_config_attribute* find_attr(const gpio_v2_line_request& request, std::uint32_t id) {
  for (std::uint32_t i = 0; i < request.config.num_attrs; ++i)
    if (request.config.attrs[i].attr.id == id) return &request.config.attrs[i];
  return nullptr;
}

TEST(Uapi2Request, FlagsOfOneLine) {
  EXPECT_EQ(uapi2_flags(input_line(0, 0).settings), GPIO_V2_LINE_FLAG_INPUT | GPIO_V2_LINE_FLAG_EDGE_RISING |
                                                        GPIO_V2_LINE_FLAG_EDGE_FALLING |
                                                        GPIO_V2_LINE_FLAG_BIAS_PULL_UP | GPIO_V2_LINE_FLAG_ACTIVE_LOW);
  EXPECT_EQ(uapi2_flags(output_line(0, true).settings), GPIO_V2_LINE_FLAG_OUTPUT);
  LineSettings as_is;
  as_is.direction = LineDirection::as_is;
  as_is.bias = LineBias::pull_down;  // the kernel takes a bias only with a direction
  EXPECT_EQ(uapi2_flags(as_is), 0u);
}

TEST(Uapi2Request, MixedLinesBecomeAttributes) {
  LineRequestDesc desc{
      "facet-tests",
      {input_line(2, 5000), input_line(3, 5000), input_line(4, 0), output_line(9, true), output_line(10, false)}};
  auto request = build_uapi2_request(chip, desc);
  ASSERT_TRUE(request) << request.error().message;
  EXPECT_EQ(request->num_lines, 5u);
  EXPECT_EQ(request->offsets[0], 2u);
  EXPECT_EQ(request->offsets[4], 10u);
  EXPECT_STREQ(request->consumer, "facet-tests");
  EXPECT_EQ(request->config.flags, uapi2_flags(desc.lines[0].settings));

  const auto* flags = find_attr(*request, GPIO_V2_LINE_ATTR_ID_FLAGS);
  ASSERT_NE(flags, nullptr);
  EXPECT_EQ(flags->attr.flags, GPIO_V2_LINE_FLAG_OUTPUT);
  EXPECT_EQ(flags->mask, 0b11000u);

  const auto* debounce = find_attr(*request, GPIO_V2_LINE_ATTR_ID_DEBOUNCE);
  ASSERT_NE(debounce, nullptr);
  EXPECT_EQ(debounce->attr.debounce_period_us, 5000u);
  EXPECT_EQ(debounce->mask, 0b00011u);

  const auto* values = find_attr(*request, GPIO_V2_LINE_ATTR_ID_OUTPUT_VALUES);
  ASSERT_NE(values, nullptr);
  EXPECT_EQ(values->mask, 0b11000u);
  EXPECT_EQ(values->attr.values, 0b01000u);
  EXPECT_EQ(request->config.num_attrs, 3u);
}

TEST(Uapi2Request, RefusesBadRequests) {
  EXPECT_EQ(build_uapi2_request(chip, {"t", {}}).error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(build_uapi2_request(chip, {"t", {input_line(16, 0)}}).error().code, ErrorCode::out_of_range);
  EXPECT_EQ(build_uapi2_request(chip, {"t", {input_line(1, 0), output_line(1, false)}}).error().code,
            ErrorCode::invalid_argument);
  // Eleven distinct debounce periods need eleven attributes; the kernel takes ten.
  LineRequestDesc many{"t", {}};
  for (std::uint32_t i = 0; i < 11; ++i) many.lines.push_back(input_line(i, 1000 * (i + 1)));
  const auto refused = build_uapi2_request(chip, many);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, ErrorCode::unsupported);
  EXPECT_NE(refused.error().message.find("/dev/gpiochip9"), std::string::npos);
}

}  // namespace
}  // namespace facet::gpio
