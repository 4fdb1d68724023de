// A configured line's edges to input events (line_state.h).
#include "backends/gpio/line_state.h"

namespace facet::gpio {
namespace {

constexpr std::int64_t ns_per_ms = 1000000;

EncoderStep step_of(config::GpioStep step) {
  return step == config::GpioStep::half ? EncoderStep::half : EncoderStep::full;
}

}  // namespace

LineState::LineState(const config::GpioLine& line, std::int16_t action)
    : role_(line.role),
      action_(action),
      name_(line.name),
      debounces_(line.debounce_ms > 0),
      debouncer_(std::int64_t{line.debounce_ms} * ns_per_ms),
      decoder_(step_of(line.step)) {}

void LineState::set_found_value(bool value) {
  found_ = wanted_ = value;
  has_found_ = true;
}

Status LineState::start(LineRequest& request) {
  if (role_ == config::GpioRole::led) return {};
  software_debounce_ = debounces_ && role_ == config::GpioRole::key && !request.kernel_debounce();
  auto a = request.get_value(planned_.offsets[0]);
  if (!a) return a.error();
  if (role_ == config::GpioRole::key) {
    down_ = *a;
    debouncer_.reset(*a);
    return {};
  }
  auto b = request.get_value(planned_.offsets[1]);
  if (!b) return b.error();
  decoder_.reset(*a, *b);
  return {};
}

void LineState::push_key(std::int64_t time_ns, bool down, const EventTarget& target) {
  down_ = down;
  input::InputEvent event;
  event.time_ns = time_ns;
  event.kind = input::EventKind::key;
  event.source = input::SourceKind::gpio;
  event.device = target.device;
  event.action = action_;
  event.value = down ? 1 : 0;
  target.queue->push(event);
}

void LineState::edge(const EdgeEvent& event, std::size_t which, const EventTarget& target) {
  const bool level = event.edge == EdgeKind::rising;
  if (role_ == config::GpioRole::encoder) {
    const std::int32_t detents = decoder_.edge(static_cast<int>(which), level);
    if (detents == 0) return;
    input::InputEvent rotary;
    rotary.time_ns = event.time_ns;
    rotary.kind = input::EventKind::rotary;
    rotary.source = input::SourceKind::gpio;
    rotary.device = target.device;
    rotary.action = action_;
    rotary.value = detents;
    target.queue->push(rotary);
    return;
  }
  if (role_ != config::GpioRole::key) return;
  if (!software_debounce_) {
    // The kernel debounced, or none was asked: every change of level counts.
    if (level != down_) push_key(event.time_ns, level, target);
    return;
  }
  expire(event.time_ns, target);
  if (auto change = debouncer_.edge(event.time_ns, level)) push_key(change->time_ns, change->level, target);
}

std::optional<std::int64_t> LineState::deadline() const {
  if (!software_debounce_) return std::nullopt;
  return debouncer_.deadline();
}

void LineState::expire(std::int64_t now_ns, const EventTarget& target) {
  if (!software_debounce_) return;
  if (auto change = debouncer_.expire(now_ns)) push_key(change->time_ns, change->level, target);
}

void LineState::release(std::int64_t now_ns, const EventTarget& target) {
  if (role_ == config::GpioRole::key && down_) push_key(now_ns, false, target);
  debouncer_.reset(false);
}

}  // namespace facet::gpio
