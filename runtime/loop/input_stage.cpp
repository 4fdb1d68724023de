#include "runtime/loop/input_stage.h"

#include <algorithm>

#include "runtime/loop/clock.h"

namespace facet::loop {

Result<std::unique_ptr<InputStage>> InputStage::create(const InputStageDesc& desc) {
  if (!desc.queue) return make_error(ErrorCode::invalid_argument, "input stage: no input queue");
  Result<input::GestureRecogniser> gestures = input::GestureRecogniser::create(desc.gestures);
  if (!gestures) return gestures.error();
  return std::unique_ptr<InputStage>(new InputStage(desc, std::move(*gestures)));
}

InputStage::InputStage(const InputStageDesc& desc, input::GestureRecogniser gestures)
    : desc_(desc), gestures_(std::move(gestures)), events_(desc.queue->capacity()) {}

void InputStage::start(std::int64_t start_ns) {
  start_ns_ = start_ns;
  if (desc_.recorder) desc_.recorder->start(start_ns);
  if (desc_.replayer) desc_.replayer->start(start_ns);
}

std::int64_t InputStage::tick_at(std::int64_t now_ns) const {
  return ticks_from_ns(std::max<std::int64_t>(now_ns - start_ns_, 0));
}

std::int64_t InputStage::tick_start_ns(std::int64_t tick) const { return start_ns_ + ns_from_ticks(tick); }

void InputStage::consume(const input::InputEvent& popped, std::int64_t tick) {
  input::InputEvent& event = events_[event_count_++];
  event = popped;
  if (desc_.actions) desc_.actions->apply(event);
  if (desc_.recorder) desc_.recorder->record(tick, event);
  gestures_.feed(event, gesture_list_);
  ++consumed_;
}

const FrameInput& InputStage::run(std::int64_t now_ns) {
  const std::int64_t tick = tick_at(now_ns);
  event_count_ = 0;
  gesture_list_.clear();
  if (desc_.replayer) desc_.replayer->feed(tick, *desc_.queue);
  // At most the queue's capacity: what is pushed while the frame pops waits
  // for the next frame.
  input::InputEvent popped;
  while (event_count_ < events_.size() && desc_.queue->pop(popped)) consume(popped, tick);
  gestures_.advance(tick_start_ns(tick), gesture_list_);
  frame_.tick = tick;
  frame_.events = {events_.data(), event_count_};
  frame_.gestures = gesture_list_.gestures();
  return frame_;
}

bool InputStage::pending(std::int64_t now_ns) const {
  if (!desc_.queue->empty()) return true;
  const std::optional<std::int64_t> deadline = next_deadline();
  return deadline && *deadline <= now_ns;
}

std::optional<std::int64_t> InputStage::next_deadline() const {
  std::optional<std::int64_t> deadline = gestures_.next_deadline();
  if (desc_.replayer)
    if (const std::optional<std::int64_t> tick = desc_.replayer->next_tick()) {
      const std::int64_t replay_ns = tick_start_ns(*tick);
      deadline = deadline ? std::min(*deadline, replay_ns) : replay_ns;
    }
  return deadline;
}

}  // namespace facet::loop
