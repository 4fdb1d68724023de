# facet::gpio: GPIO keys, rotary encoders and LEDs on gpiochip lines
# (gpio_input.h), over one chip interface (gpio_chip.h) with two
# implementations: the kernel's GPIO character-device uAPI v2 directly
# (<linux/gpio.h> with GPIO_V2_GET_LINE_IOCTL) and libgpiod 1.6 (pkg-config
# libgpiod < 2). FACET_GPIO (top CMakeLists.txt): uapi2 or libgpiod builds that
# one alone and insists on it; AUTO builds both where found and makes uapi2 the
# default (armel's cross setup has the kernel's headers but no libgpiod); OFF
# builds nothing, as does a build without facet::config. Sets FACET_HAVE_GPIO.
include(CheckSymbolExists)
string(TOLOWER "${FACET_GPIO}" facet_gpio_wanted)
set(FACET_HAVE_GPIO FALSE CACHE INTERNAL "facet::gpio is built")
if(facet_gpio_wanted STREQUAL "off" OR NOT TARGET facet_config)
  return()
endif()
if(NOT facet_gpio_wanted MATCHES "^(auto|uapi2|libgpiod)$")
  message(FATAL_ERROR "FACET_GPIO=${FACET_GPIO}: expected AUTO, uapi2, libgpiod or OFF")
endif()

set(uapi2 FALSE)
set(libgpiod FALSE)
if(facet_gpio_wanted MATCHES "^(auto|uapi2)$")
  check_symbol_exists(GPIO_V2_GET_LINE_IOCTL "linux/gpio.h" FACET_GPIO_HEADERS_HAVE_UAPI2)
  if(FACET_GPIO_HEADERS_HAVE_UAPI2)
    set(uapi2 TRUE)
  endif()
  if(NOT uapi2 AND facet_gpio_wanted STREQUAL "uapi2")
    message(FATAL_ERROR "FACET_GPIO=uapi2, but <linux/gpio.h> has no GPIO_V2_GET_LINE_IOCTL (kernel headers 5.10 or later)")
  endif()
endif()
if(facet_gpio_wanted MATCHES "^(auto|libgpiod)$")
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(FACET_LIBGPIOD1 IMPORTED_TARGET GLOBAL "libgpiod<2")
  endif()
  if(FACET_LIBGPIOD1_FOUND)
    set(libgpiod TRUE)
  endif()
  if(NOT libgpiod AND facet_gpio_wanted STREQUAL "libgpiod")
    message(FATAL_ERROR "FACET_GPIO=libgpiod, but pkg-config finds no libgpiod 1.x (Debian 12's libgpiod-dev)")
  endif()
endif()
if(NOT uapi2 AND NOT libgpiod)
  message(STATUS "FACET_GPIO: neither the uAPI v2 headers nor libgpiod 1.x found; facet::gpio not built")
  return()
endif()

add_library(facet_gpio STATIC
  chip_watch.cpp
  debouncer.cpp
  gpio_chip.cpp
  gpio_input.cpp
  line_plan.cpp
  line_state.cpp
  quadrature_decoder.cpp)
add_library(facet::gpio ALIAS facet_gpio)
set_target_properties(facet_gpio PROPERTIES EXPORT_NAME gpio OUTPUT_NAME facet_gpio)
facet_target_options(facet_gpio)
target_link_libraries(facet_gpio PUBLIC facet::config facet::runtime)
if(uapi2)
  target_sources(facet_gpio PRIVATE uapi2_chip.cpp uapi2_request.cpp)
endif()
if(libgpiod)
  target_sources(facet_gpio PRIVATE libgpiod_chip.cpp)
  target_link_libraries(facet_gpio PRIVATE PkgConfig::FACET_LIBGPIOD1)
endif()
if(uapi2)
  set(default_api uapi2)
else()
  set(default_api libgpiod)
endif()
set_source_files_properties(gpio_chip.cpp PROPERTIES COMPILE_DEFINITIONS
  "FACET_GPIO_UAPI2=$<BOOL:${uapi2}>;FACET_GPIO_LIBGPIOD=$<BOOL:${libgpiod}>;FACET_GPIO_DEFAULT=GpioApi::${default_api}")
set(FACET_HAVE_GPIO TRUE CACHE INTERNAL "facet::gpio is built")
set(FACET_HAVE_GPIO_UAPI2 ${uapi2} CACHE INTERNAL "facet::gpio has the uAPI v2 implementation")
message(STATUS "facet::gpio: uapi2 ${uapi2}, libgpiod ${libgpiod}; default ${default_api}")
