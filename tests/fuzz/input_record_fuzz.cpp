// Fuzz target of the input record parser (runtime/input/input_record.h): the
// bytes as a record file. Nothing may crash, and a record the parser accepts
// must print, line by line, as text that parses to the same events; replayed
// into a small queue and the gesture recognisers, it must leave no contact
// down once every contact is cancelled.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "runtime/input/gesture_recogniser.h"
#include "runtime/input/input_record.h"
#include "runtime/input/input_replayer.h"

namespace {

using namespace facet::input;

void check_round_trip(const Recording& recording) {
  char line[max_record_line + 1];
  std::string text(line, format_record_header(recording.start_ns, line, sizeof line));
  for (const RecordedEvent& event : recording.events) text.append(line, format_record_line(event, line, sizeof line));
  const facet::Result<Recording> again = parse_recording(text, "printed");
  if (!again.ok() || again->start_ns != recording.start_ns || again->events != recording.events) std::abort();
}

void check_replay(const Recording& recording) {
  facet::Result<GestureRecogniser> gestures = GestureRecogniser::create({});
  if (!gestures.ok()) std::abort();
  InputReplayer replayer(recording);
  replayer.start(0);
  InputQueue queue(16);
  GestureList list;
  InputEvent event;
  while (replayer.next_tick()) {
    replayer.feed(*replayer.next_tick(), queue);
    while (queue.pop(event)) gestures->feed(event, list);
    list.clear();
  }
  gestures->cancel_all(0, list);
  if (gestures->contacts_down() != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const facet::Result<Recording> recording = parse_recording(text, "fuzz.rec");
  if (!recording.ok()) return 0;
  check_round_trip(*recording);
  check_replay(*recording);
  return 0;
}
