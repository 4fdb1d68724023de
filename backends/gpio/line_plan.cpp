// gpio.lines to line requests (line_plan.h).
#include "backends/gpio/line_plan.h"

#include <algorithm>

namespace facet::gpio {
namespace {

LineBias bias_of(config::GpioBias bias) {
  switch (bias) {
    case config::GpioBias::disable: return LineBias::disabled;
    case config::GpioBias::pull_up: return LineBias::pull_up;
    case config::GpioBias::pull_down: return LineBias::pull_down;
    case config::GpioBias::as_is: break;
  }
  return LineBias::as_is;
}

std::string entry_name(std::size_t index) { return "gpio.lines/" + std::to_string(index); }

Result<std::uint32_t> offset_of(const config::GpioLineRef& ref, std::uint32_t num_lines, const FindLine& find_line,
                                const std::string& where) {
  if (!ref.name.empty()) {
    auto found = find_line(ref.name);
    if (!found) return make_error(found.error().code, where + ": " + found.error().message);
    return *found;
  }
  if (ref.offset < 0 || std::uint32_t(ref.offset) >= num_lines)
    return make_error(ErrorCode::out_of_range, where + ": line " + std::to_string(ref.offset) + " (the chip has " +
                                                   std::to_string(num_lines) + " lines)");
  return std::uint32_t(ref.offset);
}

Status check_entry(const config::GpioLine& line, const std::string& where) {
  const std::size_t wanted = line.role == config::GpioRole::encoder ? 2 : 1;
  if (line.lines.size() != wanted)
    return make_error(ErrorCode::invalid_argument, where + ": " +
                                                       (wanted == 2 ? "an encoder takes two lines" : "takes one line") +
                                                       ", got " + std::to_string(line.lines.size()));
  if (line.role == config::GpioRole::led && line.name.empty())
    return make_error(ErrorCode::invalid_argument, where + ": a LED needs the \"name\" the program drives it by");
  return {};
}

// Adds the entry's lines to the request, refusing one another entry holds.
Status add_lines(ChipPlan& plan, const config::GpioLine& line, PlannedLine planned, const std::string& where) {
  for (std::size_t i = 0; i < planned.count; ++i) {
    const std::uint32_t offset = planned.offsets[i];
    const auto taken = std::find_if(plan.request.lines.begin(), plan.request.lines.end(),
                                    [&](const LineConfig& other) { return other.offset == offset; });
    if (taken != plan.request.lines.end())
      return make_error(ErrorCode::invalid_argument,
                        where + ": line " + std::to_string(offset) + " of " + plan.chip + " is used twice");
    plan.request.lines.push_back(LineConfig{offset, settings_of(line)});
  }
  plan.lines.push_back(planned);
  return {};
}

}  // namespace

std::vector<ChipLines> group_by_chip(const std::vector<config::GpioLine>& lines) {
  std::vector<ChipLines> chips;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto chip = std::find_if(chips.begin(), chips.end(), [&](const ChipLines& c) { return c.chip == lines[i].chip; });
    if (chip == chips.end()) chip = chips.insert(chips.end(), ChipLines{lines[i].chip, {}});
    chip->config_indices.push_back(i);
  }
  return chips;
}

LineSettings settings_of(const config::GpioLine& line) {
  LineSettings settings;
  const bool output = line.role == config::GpioRole::led;
  settings.direction = output ? LineDirection::output : LineDirection::input;
  settings.edge_events = !output;
  settings.active_low = line.active_low;
  settings.bias = bias_of(line.bias);
  settings.debounce_us = output ? 0 : std::uint32_t(line.debounce_ms) * 1000;
  return settings;
}

Result<ChipPlan> plan_chip(const std::vector<config::GpioLine>& lines, const ChipLines& chip, std::uint32_t num_lines,
                           const FindLine& find_line, const std::string& consumer) {
  ChipPlan plan;
  plan.chip = chip.chip;
  plan.request.consumer = consumer;
  for (std::size_t index : chip.config_indices) {
    const config::GpioLine& line = lines[index];
    const std::string where = entry_name(index) + " (" + chip.chip + ")";
    if (Status bad = check_entry(line, where); !bad) return bad.error();
    PlannedLine planned{index, {}, line.lines.size()};
    for (std::size_t i = 0; i < planned.count; ++i) {
      auto offset = offset_of(line.lines[i], num_lines, find_line, where);
      if (!offset) return offset.error();
      planned.offsets[i] = *offset;
    }
    if (Status bad = add_lines(plan, line, planned, where); !bad) return bad.error();
  }
  return plan;
}

}  // namespace facet::gpio
