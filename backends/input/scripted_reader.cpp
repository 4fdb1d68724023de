// A recorded stream played as libevdev would hand it over (scripted_reader.h).
#include "backends/input/scripted_reader.h"

namespace facet::evdev {

ReadStatus ScriptedReader::next(bool sync, input_event& event, int& error) {
  error = 0;
  if (sync) {
    if (!in_resync_ || position_ == events_.size()) {
      in_resync_ = false;
      return ReadStatus::again;
    }
    event = events_[position_++];
    if (event.type == EV_SYN && event.code == SYN_REPORT) in_resync_ = false;
    return ReadStatus::sync;
  }
  in_resync_ = false;  // a reader that stops asking for the resync drops it, as libevdev does
  if (position_ == events_.size()) return removed_ ? ReadStatus::gone : ReadStatus::again;
  event = events_[position_++];
  if (event.type == EV_SYN && event.code == SYN_DROPPED) {
    in_resync_ = true;
    return ReadStatus::sync;
  }
  return ReadStatus::event;
}

input_event make_event(std::int64_t time_us, unsigned int type, unsigned int code, std::int32_t value) {
  input_event event{};
  event.input_event_sec = decltype(event.input_event_sec)(time_us / 1000000);
  event.input_event_usec = decltype(event.input_event_usec)(time_us % 1000000);
  event.type = std::uint16_t(type);
  event.code = std::uint16_t(code);
  event.value = value;
  return event;
}

}  // namespace facet::evdev
