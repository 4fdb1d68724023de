// The configuration's GPIO lines (gpio.lines) to line requests: the lines
// grouped by the chip they name, and for each chip one LineRequestDesc, its
// lines' names resolved to offsets by the chip. Pure (the chip's name lookup is
// passed in), so that it is tested on the host.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "backends/gpio/gpio_chip.h"
#include "runtime/config/device_config.h"

namespace facet::gpio {

// One configured line (a key, an encoder or a LED) in a chip's request.
struct PlannedLine {
  std::size_t config_index = 0;            // its place in gpio.lines
  std::array<std::uint32_t, 2> offsets{};  // a key's or a LED's line, or an encoder's A and B
  std::size_t count = 1;                   // 1, or 2 for an encoder
};

struct ChipPlan {
  std::string chip;  // as the configuration names it
  std::vector<PlannedLine> lines;
  LineRequestDesc request;
};

// The chips gpio.lines names, in the order they first appear, each with the
// indices of its lines.
struct ChipLines {
  std::string chip;
  std::vector<std::size_t> config_indices;
};
std::vector<ChipLines> group_by_chip(const std::vector<config::GpioLine>& lines);

// A configured line's settings: keys and encoders are inputs with both edges,
// LEDs outputs (off until the caller sets output_value); active-low, bias and
// the debounce period as configured.
LineSettings settings_of(const config::GpioLine& line);

using FindLine = std::function<Result<std::uint32_t>(std::string_view name)>;

// The request for one chip's lines: names resolved through find_line, offsets
// checked against num_lines. Errors name the entry ("gpio.lines/3") and the
// chip: a name the chip lacks, an offset past its lines, a line two entries
// use, a LED with no name, an encoder without two lines.
Result<ChipPlan> plan_chip(const std::vector<config::GpioLine>& lines, const ChipLines& chip, std::uint32_t num_lines,
                           const FindLine& find_line, const std::string& consumer);

}  // namespace facet::gpio
