// facet::gpio: GPIO chips and line requests, the interface facet's GPIO input
// and outputs (gpio_input.h) use, close in shape to libgpiod 2's: a chip opened
// by name, path or label; one request for several lines, each with its own
// settings; one fd that is readable when edge events wait, the events carrying
// their line's offset and a CLOCK_MONOTONIC timestamp; values read and set by
// offset. Two implementations, chosen at build time (FACET_GPIO, docs/GPIO.md):
// the kernel's GPIO character device uAPI v2 directly (<linux/gpio.h>), and
// libgpiod 1.6 (Debian 12's, over the v1 uAPI). Where both are built, a caller
// (the board's tests) may pick one at run time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/error.h"

namespace facet::gpio {

enum class GpioApi : std::uint8_t {
  uapi2 = 0,  // the GPIO character device's uAPI v2 (GPIO_V2_GET_LINE_IOCTL; kernel 5.10 and later)
  libgpiod,   // libgpiod 1.6 (the v1 uAPI: one fd per line, no kernel debounce)
};

const char* gpio_api_name(GpioApi api);
bool gpio_api_built(GpioApi api);
// The implementation FACET_GPIO chose for this build.
GpioApi default_gpio_api();

enum class LineDirection : std::uint8_t { as_is = 0, input, output };
enum class LineBias : std::uint8_t { as_is = 0, disabled, pull_up, pull_down };

struct LineSettings {
  LineDirection direction = LineDirection::input;
  bool active_low = false;  // values and edges are logical: active is 1, a rising edge goes active
  LineBias bias = LineBias::as_is;
  bool edge_events = false;       // both edges, for an input
  std::uint32_t debounce_us = 0;  // the kernel's debounce, where LineRequest::kernel_debounce()
  bool output_value = false;      // an output's logical value when requested
};

struct LineConfig {
  std::uint32_t offset = 0;
  LineSettings settings;
};

struct LineRequestDesc {
  std::string consumer = "facet";  // the name the kernel shows as the lines' user
  std::vector<LineConfig> lines;   // distinct offsets
};

enum class EdgeKind : std::uint8_t { rising = 0, falling };

struct EdgeEvent {
  std::int64_t time_ns = 0;  // CLOCK_MONOTONIC, the kernel's stamp
  std::uint32_t offset = 0;
  EdgeKind edge = EdgeKind::rising;
};

class LineRequest {
 public:
  virtual ~LineRequest() = default;
  // Readable when edge events wait; -1 when no line asked for them.
  virtual int fd() const = 0;
  // Edge events waiting, oldest first, into `out` without blocking: how many;
  // 0 when none wait. device_lost when the chip has gone (ENODEV).
  virtual Result<std::size_t> read_edge_events(std::span<EdgeEvent> out) = 0;
  // A requested line's logical value.
  virtual Result<bool> get_value(std::uint32_t offset) = 0;
  virtual Status set_value(std::uint32_t offset, bool active) = 0;
  // Whether the kernel applies LineSettings::debounce_us (uAPI v2); otherwise
  // the caller debounces from the events' timestamps.
  virtual bool kernel_debounce() const = 0;
};

struct ChipInfo {
  std::string path;   // /dev/gpiochipN
  std::string name;   // gpiochipN
  std::string label;  // the driver's label ("pinctrl-bcm2711", "gpio-sim.0-node0")
  std::uint32_t num_lines = 0;
};

class Chip {
 public:
  virtual ~Chip() = default;
  virtual const ChipInfo& info() const = 0;
  // The offset of the line the chip names `name`; file_not_found when none does.
  virtual Result<std::uint32_t> find_line(std::string_view name) = 0;
  virtual Result<std::unique_ptr<LineRequest>> request_lines(const LineRequestDesc& desc) = 0;
};

// Opens a chip by its name ("gpiochip0"), its path ("/dev/gpiochip0"), its
// number ("0") or its label. file_not_found when no chip matches,
// unsupported when `api` is not built, device_unavailable naming the node and
// the error otherwise.
Result<std::unique_ptr<Chip>> open_chip(GpioApi api, std::string_view chip);

}  // namespace facet::gpio
