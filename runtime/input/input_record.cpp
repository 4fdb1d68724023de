#include "runtime/input/input_record.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>

#include "runtime/input/action_map.h"

namespace facet::input {
namespace {

constexpr std::string_view magic = "facet-input-record";
constexpr std::size_t event_fields = 10;
constexpr std::int64_t max_tick = std::int64_t(1) << 50;  // 745 years of ticks
constexpr std::int64_t max_time_ns = std::int64_t(1) << 62;

constexpr EventKind event_kinds[] = {EventKind::touch_down,   EventKind::touch_move, EventKind::touch_up,
                                     EventKind::touch_cancel, EventKind::key,        EventKind::rotary};
constexpr SourceKind source_kinds[] = {SourceKind::evdev, SourceKind::window, SourceKind::gpio, SourceKind::replay};

bool is_touch(EventKind kind) {
  return kind == EventKind::touch_down || kind == EventKind::touch_move || kind == EventKind::touch_up ||
         kind == EventKind::touch_cancel;
}

// One line's fields, split at blanks; at most event_fields + 1 are kept, so
// that one too many is seen.
struct Fields {
  std::string_view items[event_fields + 1];
  std::size_t count = 0;
};

Fields split(std::string_view line) {
  Fields fields;
  std::size_t i = 0;
  while (i < line.size() && fields.count < event_fields + 1) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) fields.items[fields.count++] = line.substr(begin, i - begin);
  }
  return fields;
}

// A line's position and what is wrong with it.
class LineError {
 public:
  LineError(std::string_view name, std::size_t line) : name_(name), line_(line) {}
  Error operator()(const std::string& what) const {
    return Error{ErrorCode::bad_format, std::string(name_) + ":" + std::to_string(line_) + ": " + what};
  }

 private:
  std::string_view name_;
  std::size_t line_;
};

Result<std::int64_t> number(std::string_view text, const char* field, std::int64_t low, std::int64_t high,
                            const LineError& error) {
  std::int64_t value = 0;
  const auto [end, failure] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (failure != std::errc{} || end != text.data() + text.size())
    return error(std::string(field) + " '" + std::string(text) + "' is not a whole number");
  if (value < low || value > high)
    return error(std::string(field) + " " + std::string(text) + " is outside " + std::to_string(low) + ".." +
                 std::to_string(high));
  return value;
}

template <class Kind, std::size_t n>
std::optional<Kind> kind_named(std::string_view text, const Kind (&kinds)[n], const char* (*name)(Kind)) {
  for (Kind kind : kinds)
    if (text == name(kind)) return kind;
  return std::nullopt;
}

// The fields after the tick, the time, the kind and the source, checked for the kind.
Status read_payload(const Fields& f, InputEvent& e, const LineError& error) {
  const bool touch = is_touch(e.kind);
  const Result<std::int64_t> device = number(f.items[4], "device", 0, 255, error);
  if (!device) return device.error();
  e.device = std::uint8_t(*device);
  const Result<std::int64_t> slot_or_code =
      touch ? number(f.items[5], "slot", 0, max_touch_slots - 1, error) : number(f.items[5], "code", 0, 0xffff, error);
  if (!slot_or_code) return slot_or_code.error();
  if (touch) e.slot = std::int8_t(*slot_or_code);
  else e.code = std::uint16_t(*slot_or_code);
  const Result<std::int64_t> action = number(f.items[6], "action", no_action, ActionMap::max_actions - 1, error);
  if (!action) return action.error();
  e.action = std::int16_t(*action);
  const std::int64_t value_low = e.kind == EventKind::rotary ? -1'000'000 : 0;
  const std::int64_t value_high = e.kind == EventKind::rotary ? 1'000'000 : (e.kind == EventKind::key ? 2 : 0);
  const Result<std::int64_t> value = number(f.items[7], "value", value_low, value_high, error);
  if (!value) return value.error();
  e.value = std::int32_t(*value);
  const std::int64_t high = touch ? max_record_coordinate : 0;
  const Result<std::int64_t> x = number(f.items[8], "x", 0, high, error);
  if (!x) return x.error();
  const Result<std::int64_t> y = number(f.items[9], "y", 0, high, error);
  if (!y) return y.error();
  e.x = std::int32_t(*x);
  e.y = std::int32_t(*y);
  return {};
}

Result<RecordedEvent> read_event(const Fields& f, std::int64_t previous_tick, const LineError& error) {
  if (f.count != event_fields)
    return error("an event has " + std::to_string(event_fields) +
                 " fields (tick time_ns kind source device slot|code action value x y), this line " +
                 (f.count > event_fields ? "more" : std::to_string(f.count)));
  RecordedEvent recorded;
  const Result<std::int64_t> tick = number(f.items[0], "tick", 0, max_tick, error);
  if (!tick) return tick.error();
  if (*tick < previous_tick)
    return error("tick " + std::to_string(*tick) + " is before the previous event's " + std::to_string(previous_tick));
  recorded.tick = *tick;
  const Result<std::int64_t> time = number(f.items[1], "time_ns", 0, max_time_ns, error);
  if (!time) return time.error();
  InputEvent& e = recorded.event;
  e.time_ns = *time;
  const std::optional<EventKind> kind = kind_named(f.items[2], event_kinds, event_kind_name);
  if (!kind) return error("unknown event kind '" + std::string(f.items[2]) + "'");
  e.kind = *kind;
  const std::optional<SourceKind> source = kind_named(f.items[3], source_kinds, source_kind_name);
  if (!source) return error("unknown source '" + std::string(f.items[3]) + "'");
  e.source = *source;
  if (Status s = read_payload(f, e, error); !s) return s.error();
  return recorded;
}

// The two header lines: the format and version, then start_ns.
Status read_header_line(const Fields& f, std::size_t seen, Recording& recording, const LineError& error) {
  if (seen == 0) {
    if (f.count != 2 || f.items[0] != magic)
      return error("not an input record: the first line is 'facet-input-record " +
                   std::to_string(record_format_version) + "'");
    const Result<std::int64_t> version = number(f.items[1], "version", 0, 1'000'000, error);
    if (!version) return version.error();
    if (*version != record_format_version)
      return error("version " + std::to_string(*version) + " of the format; this build reads " +
                   std::to_string(record_format_version));
    return {};
  }
  if (f.count != 2 || f.items[0] != "start_ns") return error("the second line is 'start_ns N'");
  const Result<std::int64_t> start = number(f.items[1], "start_ns", 0, max_time_ns, error);
  if (!start) return start.error();
  recording.start_ns = *start;
  return {};
}

bool is_comment(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  return first == std::string_view::npos || line[first] == '#';
}

}  // namespace

std::size_t format_record_header(std::int64_t start_ns, char* out, std::size_t size) {
  const int n = std::snprintf(
      out, size, "%.*s %d\nstart_ns %" PRId64 "\n# tick time_ns kind source device slot|code action value x y\n",
      int(magic.size()), magic.data(), record_format_version, start_ns);
  return n < 0 ? 0 : std::min(std::size_t(n), size ? size - 1 : 0);
}

std::size_t format_record_line(const RecordedEvent& recorded, char* out, std::size_t size) {
  const InputEvent& e = recorded.event;
  const int slot_or_code = is_touch(e.kind) ? int(e.slot) : int(e.code);
  const int n = std::snprintf(out, size, "%" PRId64 " %" PRId64 " %s %s %d %d %d %" PRId32 " %" PRId32 " %" PRId32 "\n",
                              recorded.tick, e.time_ns, event_kind_name(e.kind), source_kind_name(e.source),
                              int(e.device), slot_or_code, int(e.action), e.value, e.x, e.y);
  return n < 0 ? 0 : std::min(std::size_t(n), size ? size - 1 : 0);
}

Result<Recording> parse_recording(std::string_view text, std::string_view name) {
  Recording recording;
  std::size_t headers = 0, number_of_line = 0, begin = 0;
  std::int64_t previous_tick = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    const LineError error(name, ++number_of_line);
    if (line.size() > max_record_line)
      return error("the line is longer than " + std::to_string(max_record_line) + " bytes");
    if (line.find('\0') != std::string_view::npos) return error("a NUL byte in the line");
    if (is_comment(line)) continue;
    const Fields fields = split(line.back() == '\r' ? line.substr(0, line.size() - 1) : line);
    if (headers < 2) {
      if (Status s = read_header_line(fields, headers++, recording, error); !s) return s.error();
      continue;
    }
    if (recording.events.size() == max_record_events)
      return error("more than " + std::to_string(max_record_events) + " events");
    Result<RecordedEvent> event = read_event(fields, previous_tick, error);
    if (!event) return event.error();
    previous_tick = event->tick;
    recording.events.push_back(*event);
  }
  if (headers < 2)
    return Error{ErrorCode::bad_format, std::string(name) + ": no '" + std::string(headers ? "start_ns N" : magic) +
                                            "' line: not a whole input record"};
  return recording;
}

Result<Recording> read_recording(const std::string& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file)
    return Error{errno == ENOENT ? ErrorCode::file_not_found : ErrorCode::file_unreadable,
                 path + ": " + std::strerror(errno)};
  std::string text;
  char chunk[65536];
  for (;;) {
    const std::size_t n = std::fread(chunk, 1, sizeof chunk, file.get());
    if (text.size() + n > max_record_file_bytes)
      return Error{ErrorCode::budget_exceeded, path + ": larger than " + std::to_string(max_record_file_bytes >> 20) +
                                                   " MiB, the most an input record may be"};
    text.append(chunk, n);
    if (n < sizeof chunk) break;
  }
  if (std::ferror(file.get())) return Error{ErrorCode::file_unreadable, path + ": read failed"};
  return parse_recording(text, path);
}

}  // namespace facet::input
