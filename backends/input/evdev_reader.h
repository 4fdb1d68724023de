// The seam between a device's event source and its translator: an
// EventReader answers as libevdev_next_event does (an event, an event of a
// resync, nothing now, the device gone), and pump_events() is the one read
// loop over it. The real reader is libevdev on the node (evdev_device.cpp);
// ScriptedReader (scripted_reader.h) plays a recorded stream for the host
// tests and the fuzz target, so they run this loop and the translator as the
// device does.
#pragma once

#include <linux/input.h>

#include <cstddef>

#include "backends/input/evdev_translator.h"

namespace facet::evdev {

enum class ReadStatus : unsigned char {
  event = 0,  // LIBEVDEV_READ_STATUS_SUCCESS
  sync,       // LIBEVDEV_READ_STATUS_SYNC: SYN_DROPPED in normal mode, a resync's event in sync mode
  again,      // -EAGAIN: nothing now (in sync mode: the resync is complete)
  gone,       // -ENODEV: the device was removed
  failed,     // any other error (its errno in `error`)
};

class EventReader {
 public:
  virtual ~EventReader() = default;
  // The next event; `sync` asks for a resync's events (LIBEVDEV_READ_FLAG_SYNC).
  virtual ReadStatus next(bool sync, input_event& event, int& error) = 0;
};

struct PumpResult {
  std::size_t events = 0;  // events read
  bool ended = false;      // the device is gone or failed: its contacts were cancelled
  int error = 0;           // the errno when it failed; ENODEV when it was removed
  bool more = false;       // the budget ran out with events left to read
};

// Reads at most `budget` events from `reader` into `translator`, following
// libevdev's resync protocol: on SYN_DROPPED it asks for the resync's events
// until -EAGAIN, then reads normally again. A resync cut by the budget goes on
// at the next call. On removal or an error every contact is cancelled.
PumpResult pump_events(EventReader& reader, EvdevTranslator& translator, std::size_t budget);

}  // namespace facet::evdev
