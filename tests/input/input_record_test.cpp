// The input record file (runtime/input/input_record.h): lines round-trip,
// every field is range-checked with FILE:LINE in the message, the header and
// its version are required, counts and lengths are bounded; the recorder
// writes what the parser reads; the replayer feeds events at their ticks.
#include "runtime/input/input_record.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "runtime/input/input_recorder.h"
#include "runtime/input/input_replayer.h"

namespace facet::input {
namespace {

constexpr std::string_view header = "facet-input-record 1\nstart_ns 1000\n";

RecordedEvent sample(std::int64_t tick, EventKind kind) {
  RecordedEvent r;
  r.tick = tick;
  r.event.kind = kind;
  r.event.time_ns = 123456789 + tick;
  r.event.source = SourceKind::window;
  r.event.device = 3;
  if (kind == EventKind::key) {
    r.event.code = 28;
    r.event.value = 1;
    r.event.action = 2;
  } else if (kind == EventKind::rotary) {
    r.event.code = 7;
    r.event.value = -3;
  } else {
    r.event.slot = 4;
    r.event.x = 320 * touch_subpixels + 17;
    r.event.y = 5;
  }
  return r;
}

std::string error_of(std::string_view body) {
  Result<Recording> parsed = parse_recording(std::string(header) + std::string(body), "t.rec");
  return parsed.ok() ? std::string("(accepted)") : parsed.error().message;
}

TEST(InputRecord, LinesRoundTrip) {
  std::string text(header);
  std::vector<RecordedEvent> events;
  std::int64_t tick = 0;
  for (EventKind kind : {EventKind::touch_down, EventKind::touch_move, EventKind::touch_up, EventKind::touch_cancel,
                         EventKind::key, EventKind::rotary}) {
    events.push_back(sample(tick += 800, kind));
    char line[max_record_line + 1];
    text.append(line, format_record_line(events.back(), line, sizeof line));
  }
  text += "# a comment\n\n   # another, indented\n";
  const Result<Recording> parsed = parse_recording(text, "t.rec");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ(parsed->start_ns, 1000);
  EXPECT_EQ(parsed->events, events);
}

TEST(InputRecord, TheLineFormatIsTheDocumentedOne) {
  char line[max_record_line + 1];
  format_record_line(sample(2400, EventKind::touch_down), line, sizeof line);
  EXPECT_STREQ(line, "2400 123459189 touch_down window 3 4 -1 0 81937 5\n");
  char head[160];
  format_record_header(77, head, sizeof head);
  EXPECT_EQ(std::string(head).substr(0, 32), "facet-input-record 1\nstart_ns 77");
}

TEST(InputRecord, BadLinesNameFileLineAndWhat) {
  EXPECT_EQ(
      error_of("0 0 touch_down evdev 0 0 -1 0 0\n"),
      "t.rec:3: an event has 10 fields (tick time_ns kind source device slot|code action value x y), this line 9");
  EXPECT_EQ(error_of("# c\n0 0 touch_dwn evdev 0 0 -1 0 0 0\n"), "t.rec:4: unknown event kind 'touch_dwn'");
  EXPECT_EQ(error_of("0 0 key usb 0 0 -1 0 0 0\n"), "t.rec:3: unknown source 'usb'");
  EXPECT_EQ(error_of("0 0 touch_down evdev 0 10 -1 0 0 0\n"), "t.rec:3: slot 10 is outside 0..9");
  EXPECT_EQ(error_of("0 0 touch_down evdev 256 0 -1 0 0 0\n"), "t.rec:3: device 256 is outside 0..255");
  EXPECT_EQ(error_of("0 0 touch_move evdev 0 0 -1 0 2097152 0\n"), "t.rec:3: x 2097152 is outside 0..2097151");
  EXPECT_EQ(error_of("0 0 key evdev 0 28 -1 3 0 0\n"), "t.rec:3: value 3 is outside 0..2");
  EXPECT_EQ(error_of("0 0 key evdev 0 28 64 1 0 0\n"), "t.rec:3: action 64 is outside -1..63");
  EXPECT_EQ(error_of("0 0 key evdev 0 28 -1 1 5 0\n"), "t.rec:3: x 5 is outside 0..0");
  EXPECT_EQ(error_of("0x10 0 key evdev 0 28 -1 1 0 0\n"), "t.rec:3: tick '0x10' is not a whole number");
  EXPECT_EQ(error_of("-1 0 key evdev 0 28 -1 1 0 0\n"), "t.rec:3: tick -1 is outside 0..1125899906842624");
  EXPECT_EQ(error_of("99999999999999999999 0 key evdev 0 28 -1 1 0 0\n"),
            "t.rec:3: tick '99999999999999999999' is not a whole number");
  EXPECT_EQ(error_of("10 0 key evdev 0 28 -1 1 0 0\n5 0 key evdev 0 28 -1 0 0 0\n"),
            "t.rec:4: tick 5 is before the previous event's 10");
  EXPECT_EQ(error_of("0 0 key evdev 0 28 -1 1 0 0 extra\n").substr(0, 40), "t.rec:3: an event has 10 fields (tick ti");
  std::string long_line(max_record_line + 1, '1');
  long_line.push_back('\n');
  EXPECT_EQ(error_of(long_line), "t.rec:3: the line is longer than 200 bytes");
  EXPECT_EQ(error_of(std::string("0 0 key\0 evdev", 14) + "\n"), "t.rec:3: a NUL byte in the line");
}

TEST(InputRecord, TheHeaderIsRequired) {
  auto error = [](std::string_view text) {
    Result<Recording> parsed = parse_recording(text, "h.rec");
    return parsed.ok() ? std::string("(accepted)") : parsed.error().message;
  };
  EXPECT_EQ(error(""), "h.rec: no 'facet-input-record' line: not a whole input record");
  EXPECT_EQ(error("facet-input-record 1\n"), "h.rec: no 'start_ns N' line: not a whole input record");
  EXPECT_EQ(error("facet-input-record 2\nstart_ns 0\n"), "h.rec:1: version 2 of the format; this build reads 1");
  EXPECT_EQ(error("# c\nsomething else\n"), "h.rec:2: not an input record: the first line is 'facet-input-record 1'");
  EXPECT_EQ(error("facet-input-record 1\n0 0 key evdev 0 28 -1 1 0 0\n"), "h.rec:2: the second line is 'start_ns N'");
  EXPECT_EQ(error("facet-input-record 1\r\nstart_ns 5\r\n"), "(accepted)");
}

TEST(InputRecord, ReadRecordingNamesAMissingFile) {
  const Result<Recording> missing = read_recording("/nonexistent/dir/x.rec");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.code(), ErrorCode::file_not_found);
  EXPECT_NE(missing.error().message.find("/nonexistent/dir/x.rec"), std::string::npos);
}

TEST(InputRecorder, WritesWhatTheParserReads) {
  const std::string path = (std::filesystem::temp_directory_path() / "facet_input_recorder_test.rec").string();
  Result<InputRecorder> recorder = InputRecorder::create(path);
  ASSERT_TRUE(recorder.ok());
  recorder->start(5000);
  for (std::int64_t tick = 0; tick < 100; ++tick) recorder->record(tick, sample(tick, EventKind::touch_move).event);
  ASSERT_TRUE(recorder->finish().ok());
  const Result<Recording> read = read_recording(path);
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->start_ns, 5000);
  ASSERT_EQ(read->events.size(), 100u);
  EXPECT_EQ(read->events[42], sample(42, EventKind::touch_move));
  std::filesystem::remove(path);
  EXPECT_EQ(InputRecorder::create("/nonexistent/dir/x.rec").code(), ErrorCode::file_unwritable);
}

TEST(InputReplayer, FeedsEachEventAtItsTickWithTimesMovedToThisRun) {
  Recording recording;
  recording.start_ns = 1'000'000;
  for (std::int64_t tick : {0, 0, 480, 960, 960, 960}) recording.events.push_back(sample(tick, EventKind::key));
  InputReplayer replayer(recording);
  replayer.start(0);  // this run starts 1 ms earlier on its clock
  InputQueue queue(2);
  EXPECT_EQ(replayer.next_tick(), 0);
  EXPECT_EQ(replayer.feed(479, queue), 2u);
  EXPECT_EQ(replayer.next_tick(), 480);
  InputEvent out;
  ASSERT_TRUE(queue.pop(out));
  EXPECT_EQ(out.time_ns, recording.events[0].event.time_ns - 1'000'000);
  EXPECT_EQ(replayer.feed(2000, queue), 1u) << "a full queue: the rest wait";
  queue.pop(out);
  queue.pop(out);
  EXPECT_EQ(replayer.feed(2000, queue), 2u);
  queue.pop(out);
  queue.pop(out);
  EXPECT_EQ(replayer.feed(2000, queue), 1u);
  EXPECT_EQ(replayer.next_tick(), std::nullopt);
  EXPECT_EQ(replayer.fed(), 6u);
}

}  // namespace
}  // namespace facet::input
