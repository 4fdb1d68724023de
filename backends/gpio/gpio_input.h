// GpioInput: the configuration's GPIO lines (gpio.lines) in the frame loop.
// Keys and encoders become InputEvents in the frame thread's InputQueue (key
// events with SourceKind::gpio, code 0 and the action the configuration names,
// interned in the ActionMap; rotary events in detents), so that mapping,
// gestures and record/replay treat them as evdev keys. LEDs and enables are
// driven by name and put back as they were when it goes.
//
// Everything runs on the frame thread from fds in the loop's poll set: each
// chip's line request fd, a timerfd for software debounce (libgpiod 1.6 only)
// and an inotify watch on /dev for gpiochip nodes. A chip that is missing at
// start or goes away (its node deleted, ENODEV or a hangup on its fd) gives a
// warning and its keys are released; the program keeps running, and when a
// node appears the chip is looked up again and its lines are requested again.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "backends/gpio/gpio_chip.h"
#include "runtime/config/device_config.h"
#include "runtime/input/action_map.h"
#include "runtime/input/input_queue.h"
#include "runtime/loop/event_source.h"

namespace facet::gpio {

// Where GpioInput's warnings (a chip missing or gone) and notes (a chip back)
// go; the default writes them to stderr.
using GpioLog = void (*)(config::LogLevel level, const std::string& message, void* user);

struct GpioInputDesc {
  GpioApi api = default_gpio_api();
  input::ActionMap* actions = nullptr;                  // the lines' action names are interned here
  input::InputQueue* queue = nullptr;                   // key and rotary events go here
  loop::EventSource* events = nullptr;                  // the fds are watched here
  std::string consumer = "facet";                       // the lines' user, as the kernel shows it
  std::string dev_dir = "/dev";                         // watched for gpiochip nodes that come and go
  config::LogLevel log_level = config::LogLevel::info;  // log.gpio
  GpioLog log = nullptr;
  void* log_user = nullptr;
};

class GpioInput {
 public:
  // invalid_argument when desc lacks its queue, actions or events, or an
  // action name does not intern; pool_full when the loop has no room for an
  // fd. A chip that is missing, or whose lines cannot be requested, is a
  // warning, not an error.
  static Result<std::unique_ptr<GpioInput>> create(const std::vector<config::GpioLine>& lines,
                                                   const GpioInputDesc& desc);
  ~GpioInput();
  GpioInput(const GpioInput&) = delete;
  GpioInput& operator=(const GpioInput&) = delete;

  // Drives the LED (or enable) the configuration calls `name`. invalid_argument
  // for a name no LED has; device_unavailable when its chip is not there now
  // (the value is kept and set when the chip comes back).
  Status set_output(std::string_view name, bool on);
  // The value set_output last gave `name` (before any: as the line was found).
  Result<bool> output(std::string_view name) const;

  std::size_t chip_count() const;
  // Chips whose lines are requested now.
  std::size_t chips_ready() const;
  // Looks up the chips that are not requested now once more (the /dev watch
  // does this when a gpiochip node appears).
  void retry();

 private:
  struct State;
  explicit GpioInput(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace facet::gpio
