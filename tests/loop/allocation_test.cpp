// Its own binary (it replaces operator new): once the first frame has sized
// the software backend's buffers, frames of the loop allocate nothing: the
// pacer, the statistics, the headless display's acquire, present and flips,
// the event source's waits, and a demo scene drawn by the software backend, in
// game mode and in idle mode woken by scripted events; and with the input
// stage (the queue popped, actions, gestures, the record file written).
#include <gtest/gtest.h>

#include <filesystem>

#include "apps/common/demo_scene.h"
#include "backends/display/headless/headless_display.h"
#include "backends/loop/frame_loop.h"
#include "backends/soft/soft_backend.h"
#include "runtime/loop/fake_events.h"
#include "runtime/loop/input_stage.h"
#include "tests/support/counting_allocator.h"

namespace facet::loop {
namespace {

constexpr std::int64_t ms = 1'000'000;

struct SceneApp {
  apps::DemoInstance* scene = nullptr;
  std::uint32_t frame = 0;
  long allocations_after_first = -1;  // the count when the first frame was done
  long allocations_last = -1;
  void* input_count = nullptr;  // the input test's counts
};

Status render_scene(const display::Target& target, display::PresentDesc&, void* user) {
  auto* app = static_cast<SceneApp*>(user);
  RenderTarget render_target;
  render_target.color = target.cpu.color;
  const Status rendered = app->scene->render(render_target, app->frame++);
  app->allocations_last = test::allocation_count();
  if (app->allocations_after_first < 0) app->allocations_after_first = app->allocations_last;
  return rendered;
}

void invalidate_loop(void* user) { static_cast<FrameLoop*>(user)->invalidate(); }

class LoopAllocation : public testing::TestWithParam<LoopMode> {};

// The 80x48 headless display the tests draw to, with `buffers` buffers.
std::unique_ptr<display::HeadlessDisplay> headless_display(FakeClock& clock, std::int32_t buffers) {
  display::HeadlessDesc display_desc;
  display_desc.width = 80;
  display_desc.height = 48;
  display_desc.buffers = buffers;
  display_desc.clock = &clock;
  return std::move(*display::HeadlessDisplay::create(display_desc));
}

TEST_P(LoopAllocation, FramesAfterTheFirstAllocateNothing) {
  ASSERT_TRUE(test::allocations_are_counted());
  FakeClock clock;
  auto display = headless_display(clock, 3);
  soft::SoftBackend backend;
  auto scene = std::move(*apps::find_demo_scene("icosphere")->load(backend));
  FakeEvents events(clock, 60'000 * ms);
  SceneApp app{scene.get()};

  FrameLoopDesc desc;
  desc.display = display.get();
  desc.events = &events;
  desc.clock = &clock;
  desc.pacing.mode = GetParam();
  desc.max_frames = 200;
  desc.app.user = &app;
  desc.app.render = render_scene;
  desc.app.update = [](Ticks, void*) {};
  auto loop = std::move(*FrameLoop::create(desc));
  for (int event = 0; event < 50; ++event)
    ASSERT_TRUE(events.schedule((100 + 37 * event) * ms, invalidate_loop, loop.get()).ok());

  const Result<LoopEnd> end = loop->run();
  ASSERT_TRUE(end.ok());
  const std::uint64_t frames = loop->stats().totals().frames;
  EXPECT_EQ(frames, GetParam() == LoopMode::game ? 200u : 51u);
  EXPECT_EQ(app.allocations_last, app.allocations_after_first) << "over " << frames - 1 << " frames";
}

// A producer's fd callback: a touch that goes down, moves and lifts (a tap,
// a drag, a swipe by turns) and a key, each call.
struct TouchScript {
  input::InputQueue* queue = nullptr;
  FakeClock* clock = nullptr;
  std::int32_t calls = 0;
};

void push_touches(void* user) {
  auto* script = static_cast<TouchScript*>(user);
  const std::int64_t t = script->clock->now_ns();
  const std::int32_t reach = (script->calls++ % 3) * 30 * input::touch_subpixels;
  input::InputEvent e;
  e.time_ns = t;
  e.x = e.y = 20 * input::touch_subpixels;
  e.kind = input::EventKind::touch_down;
  script->queue->push(e);
  e.kind = input::EventKind::touch_move;
  e.x += reach;
  e.time_ns = t + 5 * ms;
  script->queue->push(e);
  e.kind = input::EventKind::touch_up;
  e.time_ns = t + 10 * ms;
  script->queue->push(e);
  input::InputEvent key;
  key.kind = input::EventKind::key;
  key.code = 28;
  key.value = 1;
  key.time_ns = t;
  script->queue->push(key);
}

struct InputCount {
  std::size_t gestures = 0, events = 0;
};

TEST_P(LoopAllocation, FramesWithTheInputStageAllocateNothing) {
  FakeClock clock;
  auto display = headless_display(clock, 2);
  soft::SoftBackend backend;
  auto scene = std::move(*apps::find_demo_scene("icosphere")->load(backend));
  FakeEvents events(clock, 60'000 * ms);
  SceneApp app{scene.get()};
  input::InputQueue queue;
  input::ActionMap actions;
  ASSERT_TRUE(actions.bind_key(28, *actions.intern("select")).ok());
  const std::string path = (std::filesystem::temp_directory_path() / "facet_loop_allocation.rec").string();
  auto recorder = std::move(*input::InputRecorder::create(path));
  InputStageDesc stage_desc;
  stage_desc.queue = &queue;
  stage_desc.actions = &actions;
  stage_desc.recorder = &recorder;
  auto stage = std::move(*InputStage::create(stage_desc));
  InputCount count;

  FrameLoopDesc desc;
  desc.display = display.get();
  desc.events = &events;
  desc.clock = &clock;
  desc.pacing.mode = GetParam();
  desc.max_frames = 200;
  desc.input = stage.get();
  desc.app.user = &app;
  desc.app.render = render_scene;
  desc.app.input = [](const FrameInput& in, void* user) {
    auto* self = static_cast<InputCount*>(static_cast<SceneApp*>(user)->input_count);
    self->gestures += in.gestures.size();
    self->events += in.events.size();
  };
  app.input_count = &count;
  auto loop = std::move(*FrameLoop::create(desc));
  TouchScript script{&queue, &clock};
  for (int event = 0; event < 50; ++event)
    ASSERT_TRUE(events.schedule((100 + 61 * event) * ms, push_touches, &script).ok());

  ASSERT_TRUE(loop->run().ok());
  EXPECT_EQ(app.allocations_last, app.allocations_after_first)
      << "over " << loop->stats().totals().frames - 1 << " frames";
  EXPECT_GT(count.gestures, 10u);
  EXPECT_EQ(count.events, 200u);
  EXPECT_TRUE(recorder.finish().ok());
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Modes, LoopAllocation, testing::Values(LoopMode::game, LoopMode::idle));

}  // namespace
}  // namespace facet::loop
