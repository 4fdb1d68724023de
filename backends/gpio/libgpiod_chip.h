// libgpiod 1.6 (Debian 12's libgpiod-dev, the v1 API over the kernel's v1
// uAPI): the chip by gpiod_chip_open_lookup, its lines by
// gpiod_chip_find_line, each line requested on its own. The v1 uAPI gives one
// event fd per line; the request here watches them all through one epoll fd,
// so that it too has one fd for the loop, and sorts what it reads at once by
// timestamp. Events of different lines read at different times can still come
// out of order (docs/GPIO.md). The v1 uAPI has no debounce: kernel_debounce()
// is false, and the caller debounces from the timestamps.
#pragma once

#include <memory>
#include <string_view>

#include "backends/gpio/gpio_chip.h"

namespace facet::gpio {

Result<std::unique_ptr<Chip>> open_libgpiod_chip(std::string_view chip);

}  // namespace facet::gpio
