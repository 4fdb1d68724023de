// One device's event streams through the seam (backends/input/evdev_reader.h):
// recorded streams (tests/evdev/streams) played by ScriptedReader as libevdev
// hands them over, through pump_events and the EvdevTranslator, into an
// InputQueue. The coordinates are computed by hand from TouchTransform's
// steps (runtime/input/touch_transform.h): u = (raw - min) / (max - min + 1),
// times the panel's side, turned, in 1/256 pixel.
#include <gtest/gtest.h>

#include <vector>

#include "backends/input/evdev_reader.h"
#include "backends/input/evdev_translator.h"
#include "backends/input/scripted_reader.h"
#include "tests/evdev/event_script.h"

namespace facet::evdev {
namespace {

using input::EventKind;
using input::InputEvent;

constexpr std::int32_t px = input::touch_subpixels;

input::TouchTransform transform(std::int32_t max_x, std::int32_t max_y, Rotation rotation, std::int32_t width,
                                std::int32_t height) {
  input::TouchTransformDesc desc;
  desc.x = {0, max_x};
  desc.y = {0, max_y};
  desc.rotation = rotation;
  desc.logical_width = width;
  desc.logical_height = height;
  return *input::TouchTransform::make(desc);
}

TranslatorDesc touchscreen(Rotation rotation = Rotation::none) {
  TranslatorDesc desc;
  desc.device = 3;
  desc.touch = true;
  desc.multitouch = true;
  desc.slots = 10;
  const bool turned = rotation == Rotation::cw90 || rotation == Rotation::cw270;
  desc.transform = transform(799, 479, rotation, turned ? 480 : 800, turned ? 800 : 480);
  return desc;
}

std::vector<InputEvent> drain(input::InputQueue& queue) {
  std::vector<InputEvent> events;
  for (InputEvent event; queue.pop(event);) events.push_back(event);
  return events;
}

// What a test compares: kind, slot, position (touch) or code, value (keys, rotary).
struct Seen {
  EventKind kind;
  std::int32_t slot_or_code, x_or_value, y;
  friend bool operator==(const Seen&, const Seen&) = default;
};

std::vector<Seen> seen(const std::vector<InputEvent>& events) {
  std::vector<Seen> out;
  for (const InputEvent& event : events) {
    const bool touch = event.kind != EventKind::key && event.kind != EventKind::rotary;
    out.push_back(touch ? Seen{event.kind, event.slot, event.x, event.y}
                        : Seen{event.kind, event.code, event.value, 0});
  }
  return out;
}

void PrintTo(const Seen& s, std::ostream* os) {
  *os << input::event_kind_name(s.kind) << "(" << s.slot_or_code << ", " << s.x_or_value << ", " << s.y << ")";
}

std::vector<InputEvent> play(const TranslatorDesc& desc, const std::string& stream, std::size_t capacity = 64) {
  input::InputQueue queue(capacity);
  EvdevTranslator translator(desc, queue);
  ScriptedReader reader(test::load_stream(stream));
  const PumpResult result = pump_events(reader, translator, 10000);
  EXPECT_FALSE(result.ended);
  EXPECT_FALSE(result.more);
  EXPECT_TRUE(reader.finished());
  return drain(queue);
}

TEST(EvdevTranslator, MultitouchProtocolBGivesEachSlotItsContact) {
  const auto events = play(touchscreen(), "mt_two_fingers.events");
  const std::vector<Seen> expected = {{EventKind::touch_down, 0, 120 * px, 200 * px},
                                      {EventKind::touch_down, 1, 300 * px, 400 * px},
                                      {EventKind::touch_move, 1, 310 * px, 400 * px},
                                      {EventKind::touch_up, 0, 120 * px, 200 * px},
                                      {EventKind::touch_up, 1, 310 * px, 400 * px}};
  EXPECT_EQ(seen(events), expected);
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[0].time_ns, 1'000'000'000);
  EXPECT_EQ(events[2].time_ns, 1'010'000'000);
  for (const InputEvent& event : events) {
    EXPECT_EQ(event.source, input::SourceKind::evdev);
    EXPECT_EQ(event.device, 3);
  }
}

// Turned 90 degrees clockwise the logical image is 480 x 800 and a panel
// point (x, y) lands at (y, 800 - x) (rotation.h's logical_point).
TEST(EvdevTranslator, TouchesFollowTheDisplaysRotation) {
  const auto events = play(touchscreen(Rotation::cw90), "mt_two_fingers.events");
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(seen({events[0]})[0], (Seen{EventKind::touch_down, 0, 200 * px, (800 - 120) * px}));
  EXPECT_EQ(seen({events[2]})[0], (Seen{EventKind::touch_move, 1, 400 * px, (800 - 310) * px}));
  const auto half_turn = play(touchscreen(Rotation::cw180), "mt_two_fingers.events");
  ASSERT_EQ(half_turn.size(), 5u);
  EXPECT_EQ(seen({half_turn[1]})[0], (Seen{EventKind::touch_down, 1, (800 - 300) * px, (480 - 400) * px}));
}

TEST(EvdevTranslator, SingleTouchGoesThroughTheSamePipeline) {
  TranslatorDesc desc;
  desc.touch = true;
  desc.transform = transform(4095, 4095, Rotation::none, 800, 480);
  const auto events = play(desc, "single_touch.events");
  // 2048/4096 of 800 is 400, 1024/4096 of 480 is 120; 4095/4096 of 480 is 479.8828125.
  const std::vector<Seen> expected = {{EventKind::touch_down, 0, 400 * px, 120 * px},
                                      {EventKind::touch_move, 0, 600 * px, 240 * px},
                                      {EventKind::touch_up, 0, 600 * px, 240 * px},
                                      {EventKind::touch_down, 0, 0, 122850}};
  EXPECT_EQ(seen(events), expected);
}

TEST(EvdevTranslator, KeysKeepTheirCodeAndValueAndGetTheirAction) {
  input::ActionMap actions;
  const std::int16_t select = *actions.intern("select");
  ASSERT_TRUE(actions.bind_key(KEY_ENTER, select));
  TranslatorDesc desc;
  desc.actions = &actions;
  input::InputQueue queue(64);
  EvdevTranslator translator(desc, queue);
  ScriptedReader reader(test::load_stream("keys.events"));
  pump_events(reader, translator, 1000);
  const auto events = drain(queue);
  const std::vector<Seen> expected = {{EventKind::key, KEY_VOLUMEUP, 1, 0},
                                      {EventKind::key, KEY_VOLUMEUP, 2, 0},
                                      {EventKind::key, KEY_VOLUMEUP, 0, 0},
                                      {EventKind::key, KEY_ENTER, 1, 0},
                                      {EventKind::key, KEY_ENTER, 0, 0}};
  EXPECT_EQ(seen(events), expected);
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[0].action, input::no_action);
  EXPECT_EQ(events[3].action, select);
  EXPECT_EQ(events[1].time_ns, 3'250'000'000);
  EXPECT_EQ(translator.stats().ignored, 3u);  // the scan code, the code past KEY_MAX, the value 7
}

TEST(EvdevTranslator, RotariesGiveDetents) {
  const auto events = play(TranslatorDesc{}, "rotary.events");
  const std::vector<Seen> expected = {
      {EventKind::rotary, REL_DIAL, 1, 0}, {EventKind::rotary, REL_DIAL, -2, 0}, {EventKind::rotary, REL_WHEEL, 1, 0}};
  EXPECT_EQ(seen(events), expected);
}

TEST(EvdevTranslator, AResyncThatLosesAContactCancelsIt) {
  input::InputQueue queue(64);
  EvdevTranslator translator(touchscreen(), queue);
  ScriptedReader reader(test::load_stream("resync_lost_contact.events"));
  pump_events(reader, translator, 1000);
  EXPECT_FALSE(translator.resyncing());
  EXPECT_EQ(translator.stats().resyncs, 1u);
  EXPECT_EQ(translator.stats().cancelled, 1u);
  // The frame SYN_DROPPED cut (the move to 400, 400) never shows.
  const std::vector<Seen> expected = {{EventKind::touch_down, 0, 100 * px, 100 * px},
                                      {EventKind::touch_cancel, 0, 100 * px, 100 * px},
                                      {EventKind::touch_down, 1, 50 * px, 60 * px},
                                      {EventKind::touch_move, 1, 55 * px, 60 * px}};
  EXPECT_EQ(seen(drain(queue)), expected);
}

TEST(EvdevTranslator, RemovalMidTouchCancelsEveryContactAndReleasesKeys) {
  input::InputQueue queue(64);
  EvdevTranslator translator(touchscreen(), queue);
  ScriptedReader reader({make_event(0, EV_ABS, ABS_MT_TRACKING_ID, 1), make_event(0, EV_ABS, ABS_MT_POSITION_X, 10),
                         make_event(0, EV_ABS, ABS_MT_SLOT, 4), make_event(0, EV_ABS, ABS_MT_TRACKING_ID, 2),
                         make_event(0, EV_KEY, KEY_HOME, 1), make_event(0, EV_SYN, SYN_REPORT, 0),
                         make_event(10, EV_ABS, ABS_MT_POSITION_Y, 30)});
  reader.end_with_removal();
  const PumpResult result = pump_events(reader, translator, 1000);
  EXPECT_TRUE(result.ended);
  EXPECT_EQ(result.error, ENODEV);
  EXPECT_FALSE(translator.touching());
  const std::vector<Seen> expected = {{EventKind::touch_down, 0, 10 * px, 0}, {EventKind::touch_down, 4, 0, 0},
                                      {EventKind::key, KEY_HOME, 1, 0},       {EventKind::touch_cancel, 0, 10 * px, 0},
                                      {EventKind::touch_cancel, 4, 0, 0},     {EventKind::key, KEY_HOME, 0, 0}};
  EXPECT_EQ(seen(drain(queue)), expected);
}

// InputQueue refuses an end when full; the translator keeps it, and nothing
// new starts in that slot before it is in.
TEST(EvdevTranslator, EndsAFullQueueRefusedArePushedLater) {
  input::InputQueue queue(2);
  EvdevTranslator translator(touchscreen(), queue);
  ScriptedReader reader(test::load_stream("mt_two_fingers.events"));
  pump_events(reader, translator, 1000);
  // Two downs filled the queue; the move coalesced into nothing (no move queued), the ups were refused.
  EXPECT_TRUE(translator.touching());
  auto first = drain(queue);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[1].kind, EventKind::touch_down);
  EXPECT_TRUE(translator.flush_pending());
  const auto ends = seen(drain(queue));
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0].kind, EventKind::touch_up);
  EXPECT_EQ(ends[1].kind, EventKind::touch_up);
  EXPECT_FALSE(translator.touching());
}

TEST(EvdevTranslator, AbsurdValuesAndSlotsStayInBounds) {
  input::InputQueue queue(64);
  TranslatorDesc desc = touchscreen();
  desc.slots = 2;
  EvdevTranslator translator(desc, queue);
  ScriptedReader reader({make_event(0, EV_ABS, ABS_MT_SLOT, 1), make_event(0, EV_ABS, ABS_MT_TRACKING_ID, 5),
                         make_event(0, EV_ABS, ABS_MT_POSITION_X, INT32_MIN),
                         make_event(0, EV_ABS, ABS_MT_POSITION_Y, INT32_MAX), make_event(0, EV_ABS, ABS_MT_SLOT, 9),
                         make_event(0, EV_ABS, ABS_MT_TRACKING_ID, 6), make_event(0, EV_ABS, ABS_MT_SLOT, -3),
                         make_event(0, EV_ABS, ABS_MT_POSITION_X, 5), make_event(0, EV_SYN, SYN_REPORT, 0),
                         make_event(0, 0x1f, 0xffff, -1), make_event(0, EV_SYN, SYN_MT_REPORT, 0)});
  pump_events(reader, translator, 1000);
  const std::vector<Seen> expected = {{EventKind::touch_down, 1, 0, 480 * px - 1}};
  EXPECT_EQ(seen(drain(queue)), expected);
  EXPECT_EQ(translator.stats().ignored, 4u);  // slot 9's id, slot -3's x, the unknown type, SYN_MT_REPORT
}

// Thousands of events in one frame and a flood of frames: the reads stop at
// the budget, the queue coalesces the moves, the last position and the end
// arrive, and nothing grows.
TEST(EvdevTranslator, AFloodIsReadInBoundedStepsAndEndsClean) {
  input::InputQueue queue(16);
  EvdevTranslator translator(touchscreen(), queue);
  ScriptedReader reader({make_event(0, EV_ABS, ABS_MT_TRACKING_ID, 1), make_event(0, EV_SYN, SYN_REPORT, 0)});
  for (int i = 0; i < 5000; ++i) reader.append(make_event(1, EV_ABS, ABS_MT_POSITION_X, i % 800));
  for (int i = 0; i < 3000; ++i) {
    reader.append(make_event(2 + i, EV_ABS, ABS_MT_POSITION_X, i % 700));
    reader.append(make_event(2 + i, EV_SYN, SYN_REPORT, 0));
  }
  reader.append(make_event(9000, EV_ABS, ABS_MT_TRACKING_ID, -1));
  reader.append(make_event(9000, EV_SYN, SYN_REPORT, 0));
  std::size_t wakes = 0;
  std::vector<InputEvent> got;
  for (PumpResult result; wakes == 0 || result.more; ++wakes) {
    result = pump_events(reader, translator, 256);
    EXPECT_LE(result.events, 256u);
    // The frame's input stage: take the queue, let refused ends in, take those.
    for (const InputEvent& event : drain(queue)) got.push_back(event);
    translator.flush_pending();
    for (const InputEvent& event : drain(queue)) got.push_back(event);
  }
  EXPECT_GE(wakes, (5000u + 6000u) / 256u);
  EXPECT_EQ(queue.capacity(), 16u);
  ASSERT_GE(got.size(), 3u);
  EXPECT_EQ(got.front().kind, EventKind::touch_down);
  EXPECT_EQ(got.back().kind, EventKind::touch_up);
  EXPECT_EQ(got.back().x, 2999 % 700 * px);
  EXPECT_FALSE(translator.touching());
}

// A SYN_DROPPED storm: every resync cut short by the next drop; no contact is
// left down once the device settles.
TEST(EvdevTranslator, SynDroppedFloodLeavesNoTouchDown) {
  input::InputQueue queue(64);
  EvdevTranslator translator(touchscreen(), queue);
  ScriptedReader reader({make_event(0, EV_ABS, ABS_MT_TRACKING_ID, 1), make_event(0, EV_SYN, SYN_REPORT, 0)});
  for (int i = 0; i < 500; ++i) {
    reader.append(make_event(1 + i, EV_ABS, ABS_MT_POSITION_X, i));
    reader.append(make_event(1 + i, EV_SYN, SYN_DROPPED, 0));
  }
  reader.append(make_event(600, EV_ABS, ABS_MT_TRACKING_ID, -1));
  reader.append(make_event(600, EV_SYN, SYN_REPORT, 0));
  pump_events(reader, translator, 100000);
  EXPECT_EQ(translator.stats().resyncs, 500u);
  EXPECT_FALSE(translator.touching());
  const auto events = seen(drain(queue));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, EventKind::touch_down);
  EXPECT_EQ(events[1].kind, EventKind::touch_cancel);
}

}  // namespace
}  // namespace facet::evdev
