// The frame loop's input stage (runtime/loop/input_stage.h) on a fake clock
// with the headless display: scripted producers push into the queue from the
// loop's wait, the frame pops once, maps keys to actions, recognises gestures
// and hands both to the application; a gesture deadline wakes an idle loop;
// a recording made while consuming a scripted stream replays to the same
// frames, byte for byte, and two replays agree.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "backends/display/headless/headless_display.h"
#include "backends/loop/event_loop.h"
#include "backends/loop/frame_loop.h"
#include "runtime/loop/fake_events.h"

namespace facet::loop {
namespace {

constexpr std::int64_t ms = 1'000'000;
constexpr std::int32_t px = input::touch_subpixels;
constexpr std::uint16_t key_enter = 28;  // linux/input-event-codes.h KEY_ENTER

// A batch of events a producer pushes from its fd callback at one time.
struct Batch {
  input::InputQueue* queue = nullptr;
  std::vector<input::InputEvent> events;
};

void push_batch(void* user) {
  auto* batch = static_cast<Batch*>(user);
  for (const input::InputEvent& e : batch->events) batch->queue->push(e);
}

input::InputEvent touch(input::EventKind kind, std::int64_t t_ms, std::int32_t x, std::int32_t y,
                        std::int8_t slot = 0) {
  input::InputEvent e;
  e.kind = kind;
  e.time_ns = t_ms * ms;
  e.x = x * px;
  e.y = y * px;
  e.slot = slot;
  return e;
}

input::InputEvent key(std::int64_t t_ms, std::int32_t value) {
  input::InputEvent e;
  e.kind = input::EventKind::key;
  e.time_ns = t_ms * ms;
  e.code = key_enter;
  e.value = value;
  return e;
}

// The scripted stream: a tap, a long press, a drag that ends in a swipe, a
// pinch, Enter pressed and released; times in ms.
std::vector<std::pair<std::int64_t, std::vector<input::InputEvent>>> script() {
  using input::EventKind;
  return {
      {100, {touch(EventKind::touch_down, 100, 10, 10)}},
      {150, {touch(EventKind::touch_up, 150, 11, 10)}},
      {1000, {touch(EventKind::touch_down, 1000, 20, 8)}},
      {2000, {touch(EventKind::touch_up, 2000, 20, 8)}},
      {3000, {touch(EventKind::touch_down, 3000, 2, 2), touch(EventKind::touch_move, 3010, 10, 3)}},
      {3040, {touch(EventKind::touch_move, 3040, 30, 4), touch(EventKind::touch_move, 3060, 50, 5)}},
      {3080, {touch(EventKind::touch_up, 3080, 60, 5)}},
      {4000, {touch(EventKind::touch_down, 4000, 10, 8, 0), touch(EventKind::touch_down, 4000, 40, 8, 1)}},
      {4050, {touch(EventKind::touch_move, 4050, 70, 8, 1)}},
      {4100, {touch(EventKind::touch_up, 4100, 70, 8, 1), touch(EventKind::touch_up, 4100, 10, 8, 0)}},
      {4500, {key(4500, 1)}},
      {4600, {key(4600, 0)}},
  };
}

// An application whose picture follows its input: each gesture and event
// leaves a mark that every later frame shows, so frames differ as soon as the
// input of any frame differs.
struct InputApp {
  std::uint32_t state = 2166136261u;  // FNV-1a over what it was handed
  Ticks ticks = 0;
  std::int16_t select = -1;
  int selects = 0;
  std::vector<input::Gesture> gestures;
  std::vector<std::uint64_t> frame_hashes;
  std::vector<std::int64_t> input_ticks;  // the ticks of frames that had input

  void mix(std::int64_t v) {
    for (int i = 0; i < 8; ++i) state = (state ^ std::uint8_t(v >> (8 * i))) * 16777619u;
  }
  FrameApp app() {
    FrameApp a;
    a.user = this;
    a.input = [](const FrameInput& in, void* user) {
      auto* self = static_cast<InputApp*>(user);
      if (!in.events.empty() || !in.gestures.empty()) self->input_ticks.push_back(in.tick);
      for (const input::InputEvent& e : in.events) {
        self->mix(e.x ^ (std::int64_t(e.kind) << 40) ^ e.time_ns);
        if (e.action == self->select && e.value == 1) ++self->selects;
      }
      for (const input::Gesture& g : in.gestures) {
        self->gestures.push_back(g);
        self->mix(std::int64_t(g.kind) << 48 ^ std::int64_t(g.phase) << 40 ^ g.x ^ g.scale ^ g.time_ns);
      }
    };
    a.update = [](Ticks step, void* user) { static_cast<InputApp*>(user)->ticks += step; };
    a.render = [](const display::Target& target, display::PresentDesc&, void* user) -> Status {
      auto* self = static_cast<InputApp*>(user);
      const ColorSurface& c = target.cpu.color;
      auto* pixels = static_cast<std::uint32_t*>(c.pixels);
      std::uint64_t hash = 1469598103934665603ull;
      for (std::int32_t i = 0; i < c.width * c.height; ++i) {
        pixels[i] = self->state ^ std::uint32_t(self->ticks * 2654435761u) ^ std::uint32_t(i);
        hash = (hash ^ pixels[i]) * 1099511628211ull;
      }
      self->frame_hashes.push_back(hash);
      return {};
    };
    return a;
  }
};

struct LoopRun {
  std::vector<std::uint64_t> frames;
  std::vector<input::Gesture> gestures;
  std::vector<std::int64_t> input_ticks;
  int selects = 0;
  std::uint64_t consumed = 0;
};

// The loop for 6 simulated seconds on a 50 Hz headless display (idle mode: to
// the fake events' end; game mode: 300 frames); the scripted
// stream when `scripted`, else only what the replayer feeds.
LoopRun run_loop(LoopMode mode, bool scripted, input::InputRecorder* recorder, input::InputReplayer* replayer) {
  FakeClock clock(7 * ms);
  display::HeadlessDesc display_desc;
  display_desc.width = 16;
  display_desc.height = 8;
  display_desc.refresh_mhz = 50000;
  display_desc.clock = &clock;
  auto display = std::move(*display::HeadlessDisplay::create(display_desc));
  FakeEvents events(clock, 6000 * ms);
  input::InputQueue queue(64);
  input::ActionMap actions;
  InputApp app;
  app.select = *actions.intern("select");
  EXPECT_TRUE(actions.bind_key(key_enter, app.select).ok());
  InputStageDesc stage_desc;
  stage_desc.queue = &queue;
  stage_desc.actions = &actions;
  stage_desc.recorder = recorder;
  stage_desc.replayer = replayer;
  auto stage = std::move(*InputStage::create(stage_desc));
  std::vector<Batch> batches;
  for (auto& [t, list] : script()) batches.push_back({&queue, list});
  if (scripted) {
    std::size_t i = 0;
    for (auto& [t, list] : script()) EXPECT_TRUE(events.schedule(t * ms, push_batch, &batches[i++]).ok());
  }
  FrameLoopDesc desc;
  desc.display = display.get();
  desc.events = &events;
  desc.clock = &clock;
  desc.pacing.mode = mode;
  desc.max_frames = mode == LoopMode::game ? 300 : 0;  // game mode never waits for the end: 6 s at 50 Hz
  desc.app = app.app();
  desc.input = stage.get();
  auto loop = std::move(*FrameLoop::create(desc));
  EXPECT_TRUE(loop->run().ok());
  return {app.frame_hashes, app.gestures, app.input_ticks, app.selects, stage->consumed()};
}

std::vector<input::GestureKind> ended_kinds(const std::vector<input::Gesture>& gestures) {
  std::vector<input::GestureKind> kinds;
  for (const input::Gesture& g : gestures)
    if (g.phase == input::GesturePhase::ended || g.kind == input::GestureKind::long_press) kinds.push_back(g.kind);
  return kinds;
}

class InputStageModes : public testing::TestWithParam<LoopMode> {};

TEST_P(InputStageModes, TheAppGetsEventsActionsAndGestures) {
  const LoopRun run = run_loop(GetParam(), true, nullptr, nullptr);
  using input::GestureKind;
  EXPECT_EQ(ended_kinds(run.gestures), (std::vector{GestureKind::tap, GestureKind::long_press, GestureKind::long_press,
                                                    GestureKind::drag, GestureKind::swipe, GestureKind::pinch}));
  EXPECT_EQ(run.selects, 1) << "Enter is the select action";
  EXPECT_EQ(run.consumed, 16u);
  // The long press is stamped with its deadline, 500 ms after its down.
  for (const input::Gesture& g : run.gestures)
    if (g.kind == GestureKind::long_press && g.phase == input::GesturePhase::began) {
      EXPECT_EQ(g.time_ns, 1500 * ms);
    }
}

TEST(InputStageIdle, AGestureDeadlineWakesTheLoop) {
  // Idle mode draws only when something is due: the tap's double-tap window
  // (150 + 300 ms) and the long press (1000 + 500 ms) are deadlines of their
  // own, with no event at those times, and each gets its frame.
  const LoopRun run = run_loop(LoopMode::idle, true, nullptr, nullptr);
  const auto has = [&](std::int64_t t_ms) {
    const std::int64_t tick = ticks_from_ns(t_ms * ms - 7 * ms);
    return std::find(run.input_ticks.begin(), run.input_ticks.end(), tick) != run.input_ticks.end();
  };
  EXPECT_TRUE(has(450)) << "the tap, at the end of its window";
  EXPECT_TRUE(has(1500)) << "the long press";
  EXPECT_LT(run.frames.size(), 40u) << "idle: frames only for input";
}

TEST_P(InputStageModes, ARecordingOfAScriptedStreamReplaysToTheSameFrames) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("facet_input_stage_" + std::to_string(int(GetParam())) + ".rec"))
          .string();
  Result<input::InputRecorder> recorder = input::InputRecorder::create(path);
  ASSERT_TRUE(recorder.ok());
  const LoopRun recorded = run_loop(GetParam(), true, &*recorder, nullptr);
  ASSERT_TRUE(recorder->finish().ok());
  EXPECT_EQ(recorder->recorded(), 16u);
  Result<input::Recording> recording = input::read_recording(path);
  ASSERT_TRUE(recording.ok()) << recording.error().message;
  std::filesystem::remove(path);

  input::InputReplayer first(*recording), second(*recording);
  const LoopRun replayed = run_loop(GetParam(), false, nullptr, &first);
  const LoopRun again = run_loop(GetParam(), false, nullptr, &second);
  EXPECT_EQ(first.fed(), 16u);
  ASSERT_GT(recorded.frames.size(), 10u);
  EXPECT_EQ(replayed.frames, recorded.frames);
  EXPECT_EQ(replayed.gestures, recorded.gestures);
  EXPECT_EQ(replayed.input_ticks, recorded.input_ticks);
  EXPECT_EQ(again.frames, replayed.frames);
}

INSTANTIATE_TEST_SUITE_P(Modes, InputStageModes, testing::Values(LoopMode::game, LoopMode::idle));

// On the real clock: an idle loop with nothing else to do sleeps in poll()
// until the timerfd the long press's deadline armed fires. Asserts what
// happened, not how fast: the app saw the long press and stopped the loop
// before the 5 s fallback wake.
TEST(InputStageEventLoop, TheTimerfdWakesAnIdleLoopForALongPress) {
  SteadyClock clock;
  display::HeadlessDesc display_desc;
  display_desc.width = 16;
  display_desc.height = 8;
  display_desc.clock = &clock;
  auto display = std::move(*display::HeadlessDisplay::create(display_desc));
  auto events = std::move(*EventLoop::create({false}));
  input::InputQueue queue(8);
  InputStageDesc stage_desc;
  stage_desc.queue = &queue;
  stage_desc.gestures.long_press_ns = 30 * ms;
  auto stage = std::move(*InputStage::create(stage_desc));
  struct App {
    FrameLoop* loop = nullptr;
    bool long_press = false;
  } app;
  FrameLoopDesc desc;
  desc.display = display.get();
  desc.events = events.get();
  desc.clock = &clock;
  desc.pacing.mode = LoopMode::idle;
  desc.max_frames = 10;
  desc.input = stage.get();
  desc.app.user = &app;
  desc.app.render = [](const display::Target&, display::PresentDesc&, void*) -> Status { return {}; };
  desc.app.input = [](const FrameInput& in, void* user) {
    auto* self = static_cast<App*>(user);
    for (const input::Gesture& g : in.gestures)
      if (g.kind == input::GestureKind::long_press && g.phase == input::GesturePhase::began) {
        self->long_press = true;
        self->loop->stop();
      }
  };
  auto loop = std::move(*FrameLoop::create(desc));
  app.loop = loop.get();
  loop->wake_at(clock.now_ns() + 5000 * ms);  // a fallback, so that a broken deadline fails instead of hanging
  input::InputEvent down = touch(input::EventKind::touch_down, 0, 4, 4);
  down.time_ns = clock.now_ns();
  queue.push(down);
  const Result<LoopEnd> end = loop->run();
  ASSERT_TRUE(end.ok());
  EXPECT_TRUE(app.long_press);
  EXPECT_EQ(*end, LoopEnd::stopped);
  EXPECT_LE(loop->stats().totals().frames, 3u) << "the first frame, the down's, the long press's";
}

TEST(InputStage, AFloodLargerThanTheQueueIsBoundedAndLeavesNothingDown) {
  FakeClock clock;
  input::InputQueue queue(256);
  InputStageDesc desc;
  desc.queue = &queue;
  auto stage = std::move(*InputStage::create(desc));
  stage->start(0);
  // 10000 events in one frame: 8 contacts down, then moves (which coalesce
  // once the queue is full); the releases come after the frame.
  for (std::int8_t slot = 0; slot < 8; ++slot) queue.push(touch(input::EventKind::touch_down, 1, 10 + slot, 10, slot));
  for (int i = 0; i < 10000; ++i)
    queue.push(touch(input::EventKind::touch_move, 2, i % 300, i % 200, std::int8_t(i % 8)));
  EXPECT_EQ(queue.size(), 256u);
  const FrameInput& frame = stage->run(10 * ms);
  EXPECT_EQ(frame.events.size(), 256u);
  EXPECT_LE(frame.gestures.size(), input::GestureList::capacity);
  EXPECT_EQ(stage->gestures().contacts_down(), 8u);
  for (std::int8_t slot = 0; slot < 8; ++slot) queue.push(touch(input::EventKind::touch_cancel, 3, 0, 0, slot));
  stage->run(20 * ms);
  EXPECT_EQ(stage->gestures().contacts_down(), 0u);
  EXPECT_FALSE(stage->pending(30 * ms));
  EXPECT_EQ(InputStage::create({}).code(), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace facet::loop
