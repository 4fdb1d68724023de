// The gesture recognisers on hand-made event streams: each gesture, its
// thresholds (in pixels, and in millimetres from a panel's size, turned with
// the display), touch_cancel mid-gesture, a second device left out, a flood of
// events (bounded output, nothing left down), and the integer geometry.
#include "runtime/input/gesture_recogniser.h"

#include <gtest/gtest.h>

#include <vector>

#include "runtime/input/touch_transform.h"

namespace facet::input {
namespace {

constexpr std::int64_t ms = 1'000'000;
constexpr std::int32_t px = touch_subpixels;

InputEvent touch(EventKind kind, std::int64_t t_ms, std::int32_t x_px, std::int32_t y_px, std::int8_t slot = 0) {
  InputEvent e;
  e.kind = kind;
  e.time_ns = t_ms * ms;
  e.x = x_px * px;
  e.y = y_px * px;
  e.slot = slot;
  return e;
}
InputEvent down(std::int64_t t, std::int32_t x, std::int32_t y, std::int8_t slot = 0) {
  return touch(EventKind::touch_down, t, x, y, slot);
}
InputEvent move(std::int64_t t, std::int32_t x, std::int32_t y, std::int8_t slot = 0) {
  return touch(EventKind::touch_move, t, x, y, slot);
}
InputEvent up(std::int64_t t, std::int32_t x, std::int32_t y, std::int8_t slot = 0) {
  return touch(EventKind::touch_up, t, x, y, slot);
}
InputEvent cancel(std::int64_t t, std::int8_t slot = 0) { return touch(EventKind::touch_cancel, t, 0, 0, slot); }

// The default thresholds in pixels: tap slop 16, drag slop 16, long press
// 500 ms, double tap 300 ms within 40 px, swipe 48 px at 480 px/s in 400 ms,
// pinch 24 px, rotate 10 degrees.
GestureRecogniser recogniser(GestureDesc desc = {}) {
  Result<GestureRecogniser> made = GestureRecogniser::create(desc);
  EXPECT_TRUE(made.ok());
  return std::move(*made);
}

// Feeds the events, then advances to `end_ms`; every gesture reported.
std::vector<Gesture> run(GestureRecogniser& r, const std::vector<InputEvent>& events, std::int64_t end_ms) {
  std::vector<Gesture> all;
  GestureList list;
  for (const InputEvent& e : events) {
    r.feed(e, list);
    all.insert(all.end(), list.gestures().begin(), list.gestures().end());
    list.clear();
  }
  r.advance(end_ms * ms, list);
  all.insert(all.end(), list.gestures().begin(), list.gestures().end());
  return all;
}

std::vector<GestureKind> kinds(const std::vector<Gesture>& gestures) {
  std::vector<GestureKind> out;
  for (const Gesture& g : gestures) out.push_back(g.kind);
  return out;
}

TEST(GestureTap, ReportedWhenTheDoubleTapWindowCloses) {
  GestureRecogniser r = recogniser();
  GestureList list;
  r.feed(down(0, 100, 50), list);
  r.feed(up(80, 104, 52), list);
  EXPECT_TRUE(list.empty());
  ASSERT_EQ(r.next_deadline(), 380 * ms);  // the release + 300 ms
  r.advance(379 * ms, list);
  EXPECT_TRUE(list.empty());
  r.advance(380 * ms, list);
  ASSERT_EQ(list.size(), 1u);
  const Gesture& tap = list.gestures()[0];
  EXPECT_EQ(tap.kind, GestureKind::tap);
  EXPECT_EQ(tap.time_ns, 80 * ms);
  EXPECT_EQ(tap.x, 104 * px);
  EXPECT_EQ(tap.y, 52 * px);
  EXPECT_EQ(r.next_deadline(), std::nullopt);
  EXPECT_EQ(r.contacts_down(), 0u);
}

TEST(GestureTap, AtOnceWithoutDoubleTaps) {
  GestureDesc desc;
  desc.double_tap_ns = 0;
  GestureRecogniser r = recogniser(desc);
  GestureList list;
  r.feed(down(0, 10, 10), list);
  r.feed(up(50, 10, 10), list);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list.gestures()[0].kind, GestureKind::tap);
}

TEST(GestureTap, AMoveBeyondTheSlopIsNoTap) {
  GestureRecogniser r = recogniser();
  // 17 px right: past the 16 px tap and drag slop: a drag, not a tap.
  const auto g = run(r, {down(0, 100, 100), move(30, 117, 100), up(60, 117, 100)}, 2000);
  EXPECT_EQ(kinds(g), (std::vector{GestureKind::drag, GestureKind::drag}));
  // 16 px: within the slop, a tap.
  GestureRecogniser r2 = recogniser();
  EXPECT_EQ(kinds(run(r2, {down(0, 100, 100), move(30, 116, 100), up(60, 116, 100)}, 2000)),
            (std::vector{GestureKind::tap}));
}

TEST(GestureDoubleTap, TwoTapsNearAndSoon) {
  GestureRecogniser r = recogniser();
  const auto g = run(r, {down(0, 100, 100), up(50, 100, 100), down(250, 120, 110), up(300, 121, 110)}, 5000);
  ASSERT_EQ(kinds(g), (std::vector{GestureKind::double_tap}));
  EXPECT_EQ(g[0].time_ns, 300 * ms);
  EXPECT_EQ(g[0].x, 121 * px);
}

TEST(GestureDoubleTap, TooLateOrTooFarIsTwoTaps) {
  GestureRecogniser late = recogniser();
  // The second goes down 301 ms after the first's release.
  EXPECT_EQ(kinds(run(late, {down(0, 100, 100), up(50, 100, 100), down(351, 100, 100), up(400, 100, 100)}, 5000)),
            (std::vector{GestureKind::tap, GestureKind::tap}));
  GestureRecogniser far = recogniser();
  // 41 px away: past double_tap_slop.
  const auto g = run(far, {down(0, 100, 100), up(50, 100, 100), down(100, 141, 100), up(150, 141, 100)}, 5000);
  ASSERT_EQ(kinds(g), (std::vector{GestureKind::tap, GestureKind::tap}));
  EXPECT_EQ(g[0].x, 100 * px);
  EXPECT_EQ(g[1].x, 141 * px);
}

TEST(GestureDoubleTap, ASecondPressThatDragsLeavesTheFirstATap) {
  GestureRecogniser r = recogniser();
  const auto g =
      run(r, {down(0, 100, 100), up(50, 100, 100), down(200, 100, 100), move(220, 160, 100), up(1200, 160, 100)}, 5000);
  EXPECT_EQ(kinds(g), (std::vector{GestureKind::tap, GestureKind::drag, GestureKind::drag}));
}

TEST(GestureLongPress, AtItsDeadlineThenEndedAtTheRelease) {
  GestureRecogniser r = recogniser();
  GestureList list;
  r.feed(down(1000, 30, 40), list);
  ASSERT_EQ(r.next_deadline(), 1500 * ms);
  r.feed(move(1200, 35, 44), list);  // within the slop
  r.advance(1499 * ms, list);
  EXPECT_TRUE(list.empty());
  r.advance(1700 * ms, list);  // a late frame: stamped with the deadline all the same
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list.gestures()[0].kind, GestureKind::long_press);
  EXPECT_EQ(list.gestures()[0].phase, GesturePhase::began);
  EXPECT_EQ(list.gestures()[0].time_ns, 1500 * ms);
  EXPECT_EQ(list.gestures()[0].x, 30 * px);
  list.clear();
  r.feed(up(2000, 35, 44), list);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list.gestures()[0].kind, GestureKind::long_press);
  EXPECT_EQ(list.gestures()[0].phase, GesturePhase::ended);
  list.clear();
  r.advance(9000 * ms, list);
  EXPECT_TRUE(list.empty()) << "a long press is no tap";
}

TEST(GestureLongPress, FiredByTheNextEventsTimeWithoutAFrame) {
  GestureRecogniser r = recogniser();
  // No advance() between: the release at 700 ms reports the deadline at 500 first.
  const auto g = run(r, {down(0, 10, 10), up(700, 10, 10)}, 700);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].phase, GesturePhase::began);
  EXPECT_EQ(g[0].time_ns, 500 * ms);
  EXPECT_EQ(g[1].phase, GesturePhase::ended);
}

TEST(GestureLongPress, CancelledByTouchCancel) {
  GestureRecogniser r = recogniser();
  const auto g = run(r, {down(0, 10, 10), cancel(900)}, 5000);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[1].kind, GestureKind::long_press);
  EXPECT_EQ(g[1].phase, GesturePhase::cancelled);
  EXPECT_EQ(r.contacts_down(), 0u);
}

TEST(GestureDrag, BeganChangedEnded) {
  GestureRecogniser r = recogniser();
  const auto g =
      run(r, {down(0, 100, 100), move(10, 110, 100), move(20, 120, 105), move(30, 150, 120), up(2000, 150, 120)}, 5000);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].phase, GesturePhase::began);
  EXPECT_EQ(g[0].x, 120 * px);  // the first move past 16 px
  EXPECT_EQ(g[0].dx, 20 * px);
  EXPECT_EQ(g[0].dy, 5 * px);
  EXPECT_EQ(g[1].phase, GesturePhase::changed);
  EXPECT_EQ(g[1].dx, 50 * px);
  EXPECT_EQ(g[2].phase, GesturePhase::ended);
  EXPECT_EQ(g[2].time_ns, 2000 * ms);  // slow: no swipe after it
}

TEST(GestureDrag, CancelMidDragEndsItAndLeavesNothingDown) {
  GestureRecogniser r = recogniser();
  const auto g = run(r, {down(0, 100, 100), move(10, 140, 100), cancel(20), move(30, 200, 100)}, 5000);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[1].kind, GestureKind::drag);
  EXPECT_EQ(g[1].phase, GesturePhase::cancelled);
  EXPECT_EQ(g[1].x, 140 * px);
  EXPECT_EQ(r.contacts_down(), 0u);
  // The next touch starts afresh.
  EXPECT_EQ(kinds(run(r, {down(100, 5, 5), up(120, 5, 5)}, 9000)), (std::vector{GestureKind::tap}));
}

TEST(GestureSwipe, DirectionAndSpeed) {
  struct Case {
    std::int32_t x, y;
    SwipeDirection direction;
  } cases[] = {{200, 100, SwipeDirection::right},
               {0, 100, SwipeDirection::left},
               {100, 0, SwipeDirection::up},
               {100, 200, SwipeDirection::down},
               {180, 20, SwipeDirection::right}};  // a tie goes to x
  for (const Case& c : cases) {
    GestureRecogniser r = recogniser();
    const auto g = run(r, {down(0, 100, 100), move(50, (100 + c.x) / 2, (100 + c.y) / 2), up(100, c.x, c.y)}, 5000);
    ASSERT_EQ(g.size(), 3u) << c.x << "," << c.y;  // drag began, ended; swipe
    EXPECT_EQ(g[2].kind, GestureKind::swipe);
    EXPECT_EQ(g[2].direction, c.direction) << c.x << "," << c.y;
  }
  // 100 px in 100 ms: 1000 px a second.
  GestureRecogniser r = recogniser();
  const auto g = run(r, {down(0, 100, 100), move(50, 150, 100), up(100, 200, 100)}, 5000);
  EXPECT_EQ(g.back().speed, 1000);
  EXPECT_EQ(g.back().dx, 100 * px);
}

TEST(GestureSwipe, TooSlowTooShortOrTooLongIsADragOnly) {
  // 100 px in 250 ms = 400 px/s < 480.
  GestureRecogniser slow = recogniser();
  EXPECT_EQ(kinds(run(slow, {down(0, 0, 0), move(100, 50, 0), up(250, 100, 0)}, 5000)),
            (std::vector{GestureKind::drag, GestureKind::drag}));
  // 40 px < 48, fast.
  GestureRecogniser short_one = recogniser();
  EXPECT_EQ(kinds(run(short_one, {down(0, 0, 0), move(5, 20, 0), up(10, 40, 0)}, 5000)),
            (std::vector{GestureKind::drag, GestureKind::drag}));
  // 500 ms > 400 ms, however far.
  GestureRecogniser long_one = recogniser();
  EXPECT_EQ(kinds(run(long_one, {down(0, 0, 0), move(5, 400, 0), up(500, 800, 0)}, 5000)),
            (std::vector{GestureKind::drag, GestureKind::drag}));
}

TEST(GesturePinch, ScaleAgainstTheStartDistance) {
  GestureRecogniser r = recogniser();
  const auto g = run(r,
                     {down(0, 100, 100, 0), down(10, 200, 100, 1), move(20, 210, 100, 1), move(30, 250, 100, 1),
                      move(40, 300, 100, 1), up(50, 300, 100, 1), up(60, 100, 100, 0)},
                     5000);
  // 100 px apart; 110 is within 24 px of slop; 150: began (x1.5); 200: changed (x2).
  ASSERT_EQ(kinds(g), (std::vector{GestureKind::pinch, GestureKind::pinch, GestureKind::pinch}));
  EXPECT_EQ(g[0].phase, GesturePhase::began);
  EXPECT_EQ(g[0].scale, scale_one * 3 / 2);
  EXPECT_EQ(g[0].x, 175 * px);  // the midpoint
  EXPECT_EQ(g[1].scale, 2 * scale_one);
  EXPECT_EQ(g[2].phase, GesturePhase::ended);
  EXPECT_EQ(r.contacts_down(), 0u);
}

TEST(GesturePinch, ASecondContactCancelsTheDragAndNoTapFollows) {
  GestureRecogniser r = recogniser();
  const auto g = run(r,
                     {down(0, 100, 100, 0), move(10, 130, 100, 0), down(20, 300, 100, 1), up(30, 300, 100, 1),
                      move(40, 180, 100, 0), up(50, 180, 100, 0)},
                     5000);
  // The drag began, was cancelled by the second finger; the finger left down moves no drag.
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[1].kind, GestureKind::drag);
  EXPECT_EQ(g[1].phase, GesturePhase::cancelled);
}

TEST(GestureRotate, AngleOfTheLineBetweenTheContacts) {
  GestureRecogniser r = recogniser();
  // From (100,100)-(200,100) the second contact goes round the first: 45, 90, 180, 270 degrees
  // clockwise on the screen (y down).
  const auto g = run(r,
                     {down(0, 100, 100, 0), down(0, 200, 100, 1), move(10, 171, 171, 1), move(20, 100, 200, 1),
                      move(30, 0, 100, 1), move(40, 100, 0, 1), cancel(50, 1), up(60, 100, 100, 0)},
                     5000);
  std::vector<Gesture> turns;
  for (const Gesture& each : g)
    if (each.kind == GestureKind::rotate) turns.push_back(each);
  ASSERT_EQ(turns.size(), 5u);
  EXPECT_EQ(turns[0].phase, GesturePhase::began);
  EXPECT_NEAR(turns[0].angle, 45'000, 200);  // (171,171) is 45.0 degrees within 0.2
  EXPECT_NEAR(turns[1].angle, 90'000, 1);
  EXPECT_NEAR(turns[2].angle, 180'000, 1);
  EXPECT_NEAR(turns[3].angle, 270'000, 1) << "summed past a half turn";
  EXPECT_EQ(turns[4].phase, GesturePhase::cancelled);
  EXPECT_EQ(r.contacts_down(), 0u);
}

TEST(GestureRotate, TurnedDisplayTurnsTheRawMotionSameOnScreen) {
  // A 480x320 logical image on a 320x480 panel turned 90 degrees clockwise:
  // logical (x, y) shows at panel (319 - y, x) (runtime/backend/rotation.h),
  // so a touch moving along the panel's +y moves along the picture's +x: a
  // right swipe for the user, who sees the picture upright.
  TouchTransformDesc desc;
  desc.x = {0, 319};
  desc.y = {0, 479};
  desc.rotation = Rotation::cw90;
  desc.logical_width = 480;
  desc.logical_height = 320;
  const TouchTransform transform = *TouchTransform::make(desc);
  auto at = [&](EventKind kind, std::int64_t t, std::int32_t raw_x, std::int32_t raw_y) {
    const TouchPoint p = transform.map(raw_x, raw_y);
    InputEvent e;
    e.kind = kind;
    e.time_ns = t * ms;
    e.x = p.x;
    e.y = p.y;
    return e;
  };
  GestureRecogniser r = recogniser();
  const auto g = run(r,
                     {at(EventKind::touch_down, 0, 160, 100), at(EventKind::touch_move, 40, 160, 200),
                      at(EventKind::touch_up, 80, 160, 300)},
                     5000);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[2].kind, GestureKind::swipe);
  const TouchPoint a = transform.map(160, 100), b = transform.map(160, 300);
  EXPECT_EQ(g[2].direction, b.x < a.x ? SwipeDirection::left : SwipeDirection::right);
  EXPECT_EQ(g[2].direction, SwipeDirection::right);
  EXPECT_EQ(g[2].dy, 0);
}

TEST(GestureThresholdsMm, FromThePanelSizeAndTurnedWithIt) {
  GestureDesc desc;
  // 800x480 pixels on 154x86 mm (a 7" panel): 5.19 and 5.58 px/mm; mean 5.39.
  desc.panel = {800, 480, 154, 86, Rotation::none};
  const GestureThresholds t = *resolve_gesture_thresholds(desc);
  EXPECT_TRUE(t.millimetres);
  // 4000 um x 256 x (800 x 86 + 480 x 154) / (2 x 1000 x 154 x 86) = 5517.4: 5517.
  EXPECT_EQ(t.tap_slop, 4000LL * 256 * (800 * 86 + 480 * 154) / (2 * 1000 * 154 * 86));
  EXPECT_EQ(t.tap_slop, 5517);
  // Turned 90: the logical image is 480x800 on the same panel, whose sides swap.
  desc.panel = {480, 800, 154, 86, Rotation::cw90};
  EXPECT_EQ(resolve_gesture_thresholds(desc)->tap_slop, 5517);
  // Unknown size: pixels.
  desc.panel = {480, 800, 0, 0, Rotation::none};
  const GestureThresholds p = *resolve_gesture_thresholds(desc);
  EXPECT_FALSE(p.millimetres);
  EXPECT_EQ(p.tap_slop, 16 * px);
}

TEST(GestureThresholdsMm, ATapOnADensePanelNeedsLessMotionToBreak) {
  // A 4 mm slop on a 10 px/mm panel is 40 px: a 30 px wobble is still a tap.
  GestureDesc desc;
  desc.panel = {1000, 1000, 100, 100, Rotation::none};
  GestureRecogniser r = recogniser(desc);
  EXPECT_EQ(kinds(run(r, {down(0, 100, 100), move(10, 130, 100), up(20, 130, 100)}, 5000)),
            (std::vector{GestureKind::tap}));
}

TEST(GestureThresholdsMm, BadDescriptionsNameTheField) {
  GestureDesc desc;
  desc.tap_slop.px = -1;
  Result<GestureRecogniser> made = GestureRecogniser::create(desc);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.error().message.find("tap_slop"), std::string::npos);
  desc = {};
  desc.long_press_ns = -5;
  EXPECT_NE(resolve_gesture_thresholds(desc).error().message.find("long_press_ns"), std::string::npos);
  desc = {};
  desc.panel = {0, 0, 100, 60, Rotation::none};
  EXPECT_NE(resolve_gesture_thresholds(desc).error().message.find("logical size"), std::string::npos);
}

TEST(GestureSurface, AnotherDevicesTouchesAreLeftOut) {
  GestureRecogniser r = recogniser();
  InputEvent other = down(10, 300, 300, 1);
  other.device = 1;
  InputEvent other_up = up(20, 300, 300, 1);
  other_up.device = 1;
  const auto g = run(r, {down(0, 100, 100), other, other_up, up(30, 100, 100)}, 5000);
  EXPECT_EQ(kinds(g), (std::vector{GestureKind::tap}));
}

TEST(GestureFlood, ThousandsOfEventsInAFrameStayBoundedAndNothingStaysDown) {
  GestureRecogniser r = recogniser();
  GestureList list;
  // 5000 events in one frame: two contacts pinching and turning, garbage
  // slots, moves of contacts that are not down, absurd coordinates, a
  // release without its down, and a cancel of everything at the end.
  for (int i = 0; i < 5000; ++i) {
    InputEvent e = move(i / 10, 100 + i % 700, 100 + (i * 7) % 500, std::int8_t(i % 2));
    if (i == 0) e = down(0, 100, 100, 0);
    if (i == 1) e = down(0, 200, 100, 1);
    if (i % 97 == 0) e.slot = std::int8_t(-3 + i % 20);
    if (i % 101 == 0) e.x = std::numeric_limits<std::int32_t>::max();
    if (i % 103 == 0) e.kind = EventKind::touch_up, e.slot = 7;
    r.feed(e, list);
  }
  EXPECT_LE(list.size(), GestureList::capacity);
  EXPECT_GT(list.coalesced(), 1000u);
  r.feed(cancel(600, 0), list);
  r.feed(cancel(600, 1), list);
  EXPECT_EQ(r.contacts_down(), 0u);
  EXPECT_EQ(list.gestures().back().phase, GesturePhase::cancelled);
  list.clear();
  // A fresh tap works.
  r.feed(down(1000, 5, 5), list);
  r.feed(up(1010, 5, 5), list);
  r.advance(2000 * ms, list);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list.gestures()[0].kind, GestureKind::tap);
}

TEST(GestureFlood, CancelAllLeavesNothingDown) {
  GestureRecogniser r = recogniser();
  GestureList list;
  for (std::int8_t slot = 0; slot < max_touch_slots; ++slot) r.feed(down(0, 10 * slot, 10, slot), list);
  EXPECT_EQ(r.contacts_down(), std::size_t(max_touch_slots));
  r.cancel_all(10 * ms, list);
  EXPECT_EQ(r.contacts_down(), 0u);
  EXPECT_EQ(r.next_deadline(), std::nullopt);
}

TEST(GestureMath, DirectionAndDistanceAreExactEnough) {
  EXPECT_EQ(direction_millidegrees({0, 0}, {100, 0}), 0);
  EXPECT_EQ(direction_millidegrees({0, 0}, {0, 100}), 90'000);
  EXPECT_EQ(direction_millidegrees({0, 0}, {-100, 0}), 180'000);
  EXPECT_EQ(direction_millidegrees({0, 0}, {0, -100}), -90'000);
  EXPECT_NEAR(direction_millidegrees({0, 0}, {100, 100}), 45'000, 1);
  EXPECT_NEAR(direction_millidegrees({0, 0}, {-173205, -100000}), -150'000, 1);
  EXPECT_NEAR(direction_millidegrees({0, 0}, {1, 1000000}), 89'999, 1);
  EXPECT_EQ(distance({0, 0}, {3 * px, 4 * px}), 5 * px);
  EXPECT_EQ(turn_millidegrees(170'000, -170'000), 20'000);
  EXPECT_EQ(turn_millidegrees(-170'000, 170'000), -20'000);
  EXPECT_EQ(turn_millidegrees(0, 180'000), 180'000);
}

TEST(GestureList, ChangedReportsCoalesceOnlyOverChangedOnes) {
  GestureList list;
  Gesture g;
  g.kind = GestureKind::drag;
  g.phase = GesturePhase::began;
  list.push(g);
  g.phase = GesturePhase::changed;
  for (int i = 0; i < 100; ++i) {
    g.x = i;
    list.push(g);
  }
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list.gestures()[1].x, 99);
  g.phase = GesturePhase::ended;
  list.push(g);
  g.phase = GesturePhase::changed;
  list.push(g);
  EXPECT_EQ(list.size(), 4u) << "a change after an end is kept";
}

}  // namespace
}  // namespace facet::input
