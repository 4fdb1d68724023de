// The frame loop's input stage: once a frame, on the frame thread, the
// events the producers queued (backends/input's evdev devices, backends/gpio,
// the desktop window; each pushes from its fd callback in the loop's wait)
// are popped, given their actions (ActionMap), written to the record file
// where one is made (--record), fed to the gesture recognisers, and handed to
// the application with the gestures (FrameInput). A replay (--replay) pushes
// the recorded events into the same queue at their ticks first, so a replayed
// event takes the path a live one does.
//
// Its wake-ups join the loop's wait: next_deadline() is the earliest of the
// gestures' deadlines (long press, the end of a double-tap window) and the
// replay's next event, and pending() says a frame is due for it now. Time in
// the stage is the frame's tick (ticks since the loop started) and the first
// nanosecond of that tick, so that a replay whose frames fall on the same
// ticks recognises the same gestures. Allocates nothing after create().
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/input/action_map.h"
#include "runtime/input/gesture_list.h"
#include "runtime/input/gesture_recogniser.h"
#include "runtime/input/input_queue.h"
#include "runtime/input/input_recorder.h"
#include "runtime/input/input_replayer.h"

namespace facet::loop {

struct InputStageDesc {
  input::InputQueue* queue = nullptr;         // required: where the producers push
  const input::ActionMap* actions = nullptr;  // optional: keys' actions
  input::GestureDesc gestures;
  input::InputRecorder* recorder = nullptr;  // optional: --record
  input::InputReplayer* replayer = nullptr;  // optional: --replay
};

// What the application gets each frame, valid until the next frame's stage.
struct FrameInput {
  std::int64_t tick = 0;  // loop ticks since the start
  std::span<const input::InputEvent> events;
  std::span<const input::Gesture> gestures;
};

class InputStage {
 public:
  // invalid_argument without a queue; the gesture description's error.
  static Result<std::unique_ptr<InputStage>> create(const InputStageDesc& desc);

  // The loop's start on its clock: ticks count from here, the record file's
  // header and the replay's times take it. The frame loop calls it.
  void start(std::int64_t start_ns);
  // The frame's input, for a frame that starts at now.
  const FrameInput& run(std::int64_t now_ns);
  // Whether a frame is due for input at now: queued events, a replayed event
  // whose tick has come, or a gesture deadline passed.
  bool pending(std::int64_t now_ns) const;
  std::optional<std::int64_t> next_deadline() const;

  // Every contact up and its gestures cancelled (the app loses the screen).
  void cancel_touches(std::int64_t now_ns) { gestures_.cancel_all(now_ns, gesture_list_); }
  const input::GestureRecogniser& gestures() const { return gestures_; }
  std::uint64_t consumed() const { return consumed_; }

 private:
  InputStage(const InputStageDesc& desc, input::GestureRecogniser gestures);
  std::int64_t tick_at(std::int64_t now_ns) const;
  std::int64_t tick_start_ns(std::int64_t tick) const;
  void consume(const input::InputEvent& popped, std::int64_t tick);

  InputStageDesc desc_;
  input::GestureRecogniser gestures_;
  input::GestureList gesture_list_;
  std::vector<input::InputEvent> events_;  // the queue's capacity, sized once
  std::size_t event_count_ = 0;
  FrameInput frame_;
  std::int64_t start_ns_ = 0;
  std::uint64_t consumed_ = 0;
};

}  // namespace facet::loop
