// The read loop over an EventReader (evdev_reader.h).
#include "backends/input/evdev_reader.h"

#include <cerrno>

namespace facet::evdev {

PumpResult pump_events(EventReader& reader, EvdevTranslator& translator, std::size_t budget) {
  PumpResult result;
  while (result.events < budget) {
    input_event event{};
    int error = 0;
    const ReadStatus status = reader.next(translator.resyncing(), event, error);
    switch (status) {
      case ReadStatus::event:
      case ReadStatus::sync:
        ++result.events;
        translator.feed(event);
        break;
      case ReadStatus::again:
        if (!translator.resyncing()) return result;
        translator.end_resync();
        break;
      case ReadStatus::gone:
      case ReadStatus::failed:
        translator.cancel_all();
        result.ended = true;
        result.error = status == ReadStatus::gone ? ENODEV : error;
        return result;
    }
  }
  result.more = true;
  return result;
}

}  // namespace facet::evdev
