// The input record file: what the frame consumed, one event a line, so that a
// replay on the fake clock feeds each event at the loop tick it was consumed
// at and draws the same frames. Text, so that a test's stream can be written
// by hand and a recording read and cut in an editor:
//
//   facet-input-record 1                 the format and its version: the first line that is not a comment
//   start_ns 81234000000                 the loop clock when the loop started
//   # tick time_ns kind source device slot|code action value x y
//   2400 81284000000 touch_down evdev 0 0 -1 0 25600 12800
//   2400 81284000000 key gpio 1 0 3 1 0 0
//
// tick: loop ticks (ticks_per_second, 48000 a second) since the loop started,
// of the frame that popped the event; never decreasing. time_ns: the event's
// own CLOCK_MONOTONIC stamp. kind and source: event_kind_name and
// source_kind_name. slot|code: a touch event's slot, a key or rotary event's
// evdev code. action: the action index (ActionMap) or -1. x, y: Q24.8 logical
// pixels. Blank lines and lines whose first non-blank is '#' are comments.
//
// The parser takes nothing on trust: a line longer than max_record_line, more
// than max_record_events events, a field out of its range or a number that is
// not one is refused as "FILE:LINE: what is wrong".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/input/input_event.h"

namespace facet::input {

inline constexpr int record_format_version = 1;
inline constexpr std::size_t max_record_line = 200;
inline constexpr std::size_t max_record_events = 1'000'000;
inline constexpr std::size_t max_record_file_bytes = std::size_t(64) << 20;
// The largest logical coordinate a touch may have: 8192 pixels (the largest viewport), Q24.8.
inline constexpr std::int32_t max_record_coordinate = 8192 * touch_subpixels - 1;

struct RecordedEvent {
  std::int64_t tick = 0;
  InputEvent event;
  friend bool operator==(const RecordedEvent&, const RecordedEvent&) = default;
};

struct Recording {
  std::int64_t start_ns = 0;
  std::vector<RecordedEvent> events;
};

// "facet-input-record 1\nstart_ns N\n# tick ...\n" into out (at most `size`
// bytes, terminated); its length.
std::size_t format_record_header(std::int64_t start_ns, char* out, std::size_t size);
// One event's line, ending in '\n', into out; its length. Allocates nothing.
std::size_t format_record_line(const RecordedEvent& recorded, char* out, std::size_t size);

// bad_format "NAME:LINE: ..." for the first line that is wrong; NAME is how
// messages name the text (its file).
Result<Recording> parse_recording(std::string_view text, std::string_view name);
// The file, read (file_not_found, file_unreadable, or budget_exceeded past
// max_record_file_bytes, each naming it) and parsed.
Result<Recording> read_recording(const std::string& path);

}  // namespace facet::input
