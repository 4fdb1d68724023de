// Which GPIO implementations this build has, and opening a chip through one
// (gpio_chip.h). FACET_GPIO_UAPI2, FACET_GPIO_LIBGPIOD and
// FACET_GPIO_DEFAULT come from backends/gpio/CMakeLists.txt.
#include "backends/gpio/gpio_chip.h"

#if FACET_GPIO_UAPI2
#include "backends/gpio/uapi2_chip.h"
#endif
#if FACET_GPIO_LIBGPIOD
#include "backends/gpio/libgpiod_chip.h"
#endif

namespace facet::gpio {

const char* gpio_api_name(GpioApi api) { return api == GpioApi::uapi2 ? "uapi2" : "libgpiod"; }

bool gpio_api_built(GpioApi api) {
  if (api == GpioApi::uapi2) return FACET_GPIO_UAPI2 != 0;
  return FACET_GPIO_LIBGPIOD != 0;
}

GpioApi default_gpio_api() { return FACET_GPIO_DEFAULT; }

Result<std::unique_ptr<Chip>> open_chip(GpioApi api, std::string_view chip) {
#if FACET_GPIO_UAPI2
  if (api == GpioApi::uapi2) return open_uapi2_chip(chip);
#endif
#if FACET_GPIO_LIBGPIOD
  if (api == GpioApi::libgpiod) return open_libgpiod_chip(chip);
#endif
  return make_error(ErrorCode::unsupported, std::string("GPIO chip ") + std::string(chip) + ": this build has no " +
                                                gpio_api_name(api) + " implementation (FACET_GPIO)");
}

}  // namespace facet::gpio
