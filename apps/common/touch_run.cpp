#include "apps/common/touch_run.h"

#include <limits>
#include <memory>
#include <optional>

#include "apps/common/touch_scene.h"
#include "backends/display/headless/headless_display.h"
#include "backends/loop/frame_loop.h"
#include "runtime/backend/image.h"
#include "runtime/loop/fake_events.h"

namespace facet::apps {
namespace {

// What the loop's callbacks share.
struct TouchApp {
  TouchScene* scene = nullptr;
  const TouchRunDesc* desc = nullptr;
  Image* image = nullptr;
  std::uint32_t frame = 0;

  static void input(const loop::FrameInput& in, void* user) {
    auto* app = static_cast<TouchApp*>(user);
    app->scene->input(in, app->desc->width, app->desc->height);
  }
  static void update(Ticks step, void* user) { static_cast<TouchApp*>(user)->scene->update(step); }
  static Status render(const display::Target&, display::PresentDesc&, void* user) {
    auto* app = static_cast<TouchApp*>(user);
    RenderTarget target;
    target.color = app->image->surface();
    if (Status s = app->scene->render(target); !s) return s;
    return app->desc->frame_done ? app->desc->frame_done(app->image->surface(), app->frame++, app->desc->user)
                                 : Status{};
  }
};

struct InputParts {
  std::optional<input::InputReplayer> replayer;
  std::optional<input::InputRecorder> recorder;
};

Status open_input(const TouchRunDesc& desc, InputParts& parts) {
  if (!desc.replay_path.empty()) {
    Result<input::Recording> recording = input::read_recording(desc.replay_path);
    if (!recording) return make_error(recording.code(), "--replay " + recording.error().message);
    parts.replayer.emplace(std::move(*recording));
  }
  if (!desc.record_path.empty()) {
    Result<input::InputRecorder> recorder = input::InputRecorder::create(desc.record_path);
    if (!recorder) return make_error(recorder.code(), "--record " + recorder.error().message);
    parts.recorder.emplace(std::move(*recorder));
  }
  return {};
}

Result<std::unique_ptr<display::HeadlessDisplay>> open_display(const TouchRunDesc& desc, loop::Clock& clock) {
  display::HeadlessDesc display_desc;
  display_desc.width = desc.width;
  display_desc.height = desc.height;
  display_desc.format = desc.format;
  display_desc.refresh_mhz = desc.fps * 1000;
  display_desc.clock = &clock;
  return display::HeadlessDisplay::create(display_desc);
}

}  // namespace

Status run_touch_frames(const TouchRunDesc& desc) {
  if (!desc.backend || desc.fps < 1 || desc.fps > 1000 || desc.frames < 1)
    return make_error(ErrorCode::invalid_argument, "touch run: a backend, 1..1000 fps and a frame are required");
  InputParts parts;
  if (Status s = open_input(desc, parts); !s) return s;
  Result<std::unique_ptr<TouchScene>> scene = load_touch_scene(*desc.backend);
  if (!scene) return make_error(scene.code(), "scene 'touch': " + scene.error().message);
  Result<Image> image = Image::create(desc.width, desc.height, desc.format);
  if (!image) return image.status();
  loop::FakeClock clock;
  Result<std::unique_ptr<display::HeadlessDisplay>> display = open_display(desc, clock);
  if (!display) return display.status();
  loop::FakeEvents events(clock, std::numeric_limits<std::int64_t>::max());
  input::InputQueue queue;
  loop::InputStageDesc stage_desc;
  stage_desc.queue = &queue;
  stage_desc.replayer = parts.replayer ? &*parts.replayer : nullptr;
  stage_desc.recorder = parts.recorder ? &*parts.recorder : nullptr;
  Result<std::unique_ptr<loop::InputStage>> stage = loop::InputStage::create(stage_desc);
  if (!stage) return stage.status();
  TouchApp app{scene->get(), &desc, &*image};
  loop::FrameLoopDesc loop_desc;
  loop_desc.display = display->get();
  loop_desc.events = &events;
  loop_desc.clock = &clock;
  loop_desc.pacing.mode = loop::LoopMode::game;
  loop_desc.pacing.step_ticks = ticks_per_second / Ticks(desc.fps);
  loop_desc.max_frames = desc.frames;
  loop_desc.input = stage->get();
  loop_desc.app.user = &app;
  loop_desc.app.input = TouchApp::input;
  loop_desc.app.update = TouchApp::update;
  loop_desc.app.render = TouchApp::render;
  Result<std::unique_ptr<loop::FrameLoop>> frame_loop = loop::FrameLoop::create(loop_desc);
  if (!frame_loop) return frame_loop.status();
  const Result<loop::LoopEnd> end = (*frame_loop)->run();
  const Status recorded = parts.recorder ? parts.recorder->finish() : Status{};
  if (!end) return end.status();
  return recorded.ok() ? Status{} : make_error(recorded.code(), "--record " + recorded.message());
}

}  // namespace facet::apps
