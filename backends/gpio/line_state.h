// LineState: one configured key, encoder or LED while GpioInput runs: its
// edges to InputEvents (a key through the kernel's debounce or the software
// Debouncer, an encoder through the QuadratureDecoder), and a LED's value as
// found and as last set. Platform-free apart from the LineRequest it reads
// initial levels from.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "backends/gpio/debouncer.h"
#include "backends/gpio/gpio_chip.h"
#include "backends/gpio/line_plan.h"
#include "backends/gpio/quadrature_decoder.h"
#include "runtime/config/device_config.h"
#include "runtime/input/input_queue.h"

namespace facet::gpio {

// Where a line's events go: the queue, and the chip's index as InputEvent::device.
struct EventTarget {
  input::InputQueue* queue = nullptr;
  std::uint8_t device = 0;
};

class LineState {
 public:
  LineState(const config::GpioLine& line, std::int16_t action);

  config::GpioRole role() const { return role_; }
  const std::string& name() const { return name_; }
  const PlannedLine& planned() const { return planned_; }
  bool software_debounce() const { return software_debounce_; }
  void set_planned(const PlannedLine& planned) { planned_ = planned; }

  // The lines' levels once requested: a key's or an encoder's starting point;
  // a key debounces in software where the request has no kernel debounce.
  Status start(LineRequest& request);
  // An edge of this entry's line `which` (0, or an encoder's 1 for B).
  void edge(const EdgeEvent& event, std::size_t which, const EventTarget& target);
  // The software debounce's timer: when it is due, and what it reports now.
  std::optional<std::int64_t> deadline() const;
  void expire(std::int64_t now_ns, const EventTarget& target);
  // The chip went away: a key that is down is released at now_ns.
  void release(std::int64_t now_ns, const EventTarget& target);

  // A LED: the value found before the first request, and the one wanted now.
  bool found_value() const { return found_; }
  void set_found_value(bool value);
  bool has_found_value() const { return has_found_; }
  bool wanted_value() const { return wanted_; }
  void set_wanted_value(bool value) { wanted_ = value; }

 private:
  void push_key(std::int64_t time_ns, bool down, const EventTarget& target);

  config::GpioRole role_;
  std::int16_t action_;
  std::string name_;
  bool debounces_;                  // a debounce period is configured
  bool software_debounce_ = false;  // and the request leaves it to this
  PlannedLine planned_;
  Debouncer debouncer_;
  QuadratureDecoder decoder_;
  bool down_ = false;  // a key: the level reported last
  bool found_ = false, has_found_ = false, wanted_ = false;
};

}  // namespace facet::gpio
