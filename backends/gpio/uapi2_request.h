// A line request through the uAPI v2: GPIO_V2_GET_LINE_IOCTL for all of a
// request's lines at once, so that their edge events come from one fd in the
// order they happened. Lines' settings differ by attributes (struct
// gpio_v2_line_config: the first line's flags for all, then at most
// GPIO_V2_LINE_NUM_ATTRS_MAX attributes, each for a mask of lines: other
// flags, debounce periods, output values). build_uapi2_request is that
// translation alone, tested on the host.
#pragma once

#include <linux/gpio.h>

#include <memory>

#include "backends/gpio/gpio_chip.h"

namespace facet::gpio {

// The kernel's flags for one line's settings (GPIO_V2_LINE_FLAG_*).
std::uint64_t uapi2_flags(const LineSettings& settings);
// The request for `desc`: invalid_argument for no lines or a repeated
// offset, out_of_range for an offset the chip lacks, unsupported past
// GPIO_V2_LINES_MAX lines or GPIO_V2_LINE_NUM_ATTRS_MAX attributes.
Result<gpio_v2_line_request> build_uapi2_request(const ChipInfo& chip, const LineRequestDesc& desc);

Result<std::unique_ptr<LineRequest>> request_uapi2_lines(int chip_fd, const ChipInfo& chip,
                                                         const LineRequestDesc& desc);

}  // namespace facet::gpio
