// The frame loop: drives an application and a display through a
// loop::EventSource (the poll() set of event_loop.h, or FakeEvents in tests)
// by the rules of a loop::FramePacer (game or idle mode).
//
// One frame: wait for a target (while no buffer is free and the display has
// an fd, the wait is a poll on that fd, so signals and input still come in;
// then acquire(), which waits for the flip where the display has no fd: the
// wait at the top of the frame), run the input stage where there is one (the
// queue popped once, actions, record, gestures: input_stage.h) and hand its
// events and gestures to the application, update in the pacer's steps, render
// into the target, present (queued, not waited for), and record the frame's
// statistics. Idle mode sleeps in the event source between frames until an
// fd, a deadline (wake_at, the input stage's gesture deadlines and replayed
// events) or a quit wakes it; queued input makes a frame due. Nothing is
// allocated per frame.
//
// A display that goes away (ErrorCode::device_lost from the display) ends
// run() with that error; the application may set_display() another one (the
// headless display) and run() again. The application's callbacks are plain
// function pointers with a user pointer (sokol style).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "backends/display/display.h"
#include "runtime/loop/clock.h"
#include "runtime/loop/event_source.h"
#include "runtime/loop/frame_pacer.h"
#include "runtime/loop/frame_stats.h"
#include "runtime/loop/input_stage.h"

namespace facet::loop {

struct FrameApp {
  void* user = nullptr;
  // Advances the application's time by `step` ticks (animation, particles).
  // Optional.
  void (*update)(Ticks step, void* user) = nullptr;
  // Draws the frame into target; may set present.written (a cpu target's
  // bands written to target.cpu.output). Required. A failure ends run()
  // after the frame is presented.
  Status (*render)(const display::Target& target, display::PresentDesc& present, void* user) = nullptr;
  // Whether something animates, so idle mode draws the next frame too.
  // Optional (nothing animates).
  bool (*wants_redraw)(void* user) = nullptr;
  // The frame's input events and gestures, before its updates; only with an
  // input stage. Optional.
  void (*input)(const FrameInput& input, void* user) = nullptr;
};

struct FrameLoopDesc {
  display::Display* display = nullptr;  // required
  EventSource* events = nullptr;        // required
  Clock* clock = nullptr;               // required; SteadyClock with EventLoop (its deadlines are CLOCK_MONOTONIC)
  PacerDesc pacing;
  FrameApp app;
  InputStage* input = nullptr;   // optional; the loop starts it (InputStage::start) at create()
  std::uint64_t max_frames = 0;  // run() returns after this many frames; 0: until a quit or stop()
};

enum class LoopEnd : std::uint8_t {
  quit = 0,     // the event source was asked to quit (SIGINT, SIGTERM)
  stopped,      // stop() was called
  frame_limit,  // max_frames frames were drawn
};

class FrameLoop {
 public:
  // invalid_argument for a missing display, event source, clock or render
  // callback, or pacing out of range; the event source's error when the
  // display's fd cannot be watched.
  static Result<std::unique_ptr<FrameLoop>> create(const FrameLoopDesc& desc);
  ~FrameLoop();
  FrameLoop(const FrameLoop&) = delete;
  FrameLoop& operator=(const FrameLoop&) = delete;

  // Runs frames until a quit, stop() or max_frames. An error from the display
  // (device_lost, timed_out) or from render ends it early.
  Result<LoopEnd> run();

  // Idle mode: draw a frame soon (something changed), or at time t. Callable
  // from the application's callbacks and fd callbacks.
  void invalidate() { pacer_.invalidate(); }
  void wake_at(std::int64_t t_ns) { pacer_.wake_at(t_ns); }
  // run() returns after the current frame.
  void stop() { stop_ = true; }

  // Another display (the headless one after device_lost); its fd replaces the
  // old one's in the event source, and the next frame is drawn in full.
  Status set_display(display::Display* display);

  const FrameStats& stats() const { return stats_; }
  const FramePacer& pacer() const { return pacer_; }
  display::Display& display() const { return *desc_.display; }

 private:
  FrameLoop(const FrameLoopDesc& desc, FramePacer pacer) : desc_(desc), pacer_(pacer) {}
  static void on_display_events(int fd, std::uint32_t ready, void* user);
  Status watch_display();
  std::optional<LoopEnd> ended() const;
  bool frame_due() const;
  std::optional<std::int64_t> wait_deadline() const;
  Status sleep_until_due();
  Status wait_for_target();
  Status run_frame();
  void record(const display::Target& target, std::int64_t start_ns, std::int64_t start_cpu_ns, Steps steps);

  FrameLoopDesc desc_;
  FramePacer pacer_;
  FrameStats stats_;
  FirstFailure event_failure_;
  std::int32_t display_watch_ = -1;
  bool stop_ = false;
  std::uint64_t frames_this_run_ = 0;
  std::uint64_t missed_seen_ = 0;
  std::optional<std::int64_t> previous_start_ns_;
};

}  // namespace facet::loop
