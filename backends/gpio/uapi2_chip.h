// The GPIO character device's uAPI v2 (<linux/gpio.h>, kernel 5.10 and
// later), used directly: the chip by GPIO_GET_CHIPINFO_IOCTL, its lines'
// names by GPIO_V2_GET_LINEINFO_IOCTL, several lines in one
// GPIO_V2_GET_LINE_IOCTL request (uapi2_request.h).
#pragma once

#include <memory>
#include <string_view>

#include "backends/gpio/gpio_chip.h"

namespace facet::gpio {

Result<std::unique_ptr<Chip>> open_uapi2_chip(std::string_view chip);

}  // namespace facet::gpio
