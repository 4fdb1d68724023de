#include "backends/loop/frame_loop.h"

#include <algorithm>
#include <utility>

namespace facet::loop {
namespace {

// The longest the loop polls for a flip before it asks acquire().
constexpr std::int64_t flip_poll_limit_ns = 1'000'000'000;

}  // namespace

Result<std::unique_ptr<FrameLoop>> FrameLoop::create(const FrameLoopDesc& desc) {
  if (!desc.display || !desc.events || !desc.clock || !desc.app.render)
    return make_error(ErrorCode::invalid_argument,
                      "frame loop: a display, an event source, a clock and a render "
                      "callback are required");
  Result<FramePacer> pacer = FramePacer::create(desc.pacing, desc.clock->now_ns());
  if (!pacer) return pacer.error();
  std::unique_ptr<FrameLoop> loop(new FrameLoop(desc, *pacer));
  if (desc.input) desc.input->start(desc.clock->now_ns());
  if (Status watched = loop->watch_display(); !watched) return watched.error();
  return loop;
}

FrameLoop::~FrameLoop() {
  if (display_watch_ >= 0) desc_.events->remove_fd(display_watch_);
}

Status FrameLoop::watch_display() {
  if (display_watch_ >= 0) desc_.events->remove_fd(std::exchange(display_watch_, -1));
  missed_seen_ = desc_.display->timing().missed;
  const int fd = desc_.display->event_fd();
  if (fd < 0) return {};
  Result<std::int32_t> watch = desc_.events->add_fd(fd, fd_readable, &FrameLoop::on_display_events, this);
  if (!watch) return watch.status();
  display_watch_ = *watch;
  return {};
}

Status FrameLoop::set_display(display::Display* display) {
  if (!display) return make_error(ErrorCode::invalid_argument, "frame loop: set_display(nullptr)");
  desc_.display = display;
  (void)event_failure_.take();  // the old display's failure is no longer anyone's
  pacer_.invalidate();
  return watch_display();
}

void FrameLoop::on_display_events(int, std::uint32_t, void* user) {
  auto* loop = static_cast<FrameLoop*>(user);
  loop->event_failure_.keep(loop->desc_.display->dispatch_events());
}

std::optional<LoopEnd> FrameLoop::ended() const {
  if (desc_.events->quit_requested()) return LoopEnd::quit;
  if (stop_) return LoopEnd::stopped;
  if (desc_.max_frames && frames_this_run_ >= desc_.max_frames) return LoopEnd::frame_limit;
  return std::nullopt;
}

bool FrameLoop::frame_due() const {
  const std::int64_t now = desc_.clock->now_ns();
  const bool animating = desc_.app.wants_redraw && desc_.app.wants_redraw(desc_.app.user);
  return pacer_.frame_due(now, animating) || (desc_.input && desc_.input->pending(now));
}

// The pacer's deadline, or the input stage's where that is earlier.
std::optional<std::int64_t> FrameLoop::wait_deadline() const {
  std::optional<std::int64_t> deadline = pacer_.deadline(desc_.clock->now_ns());
  if (!desc_.input) return deadline;
  const std::optional<std::int64_t> input = desc_.input->next_deadline();
  if (!input) return deadline;
  return deadline ? std::min(*deadline, *input) : *input;
}

// Idle mode, nothing due: sleep in the event source until something is.
Status FrameLoop::sleep_until_due() {
  Result<Wake> wake = desc_.events->wait_until(wait_deadline());
  stats_.count_wakeup();
  if (!wake) return wake.status();
  return event_failure_.take();
}

// Where the display has an fd, the wait for a free buffer is a poll on it,
// so that signals and input are handled while the flip is awaited. The poll
// is bounded: a flip that does not come is left to acquire(), whose own wait
// ends in timed_out.
Status FrameLoop::wait_for_target() {
  display::Display& display = *desc_.display;
  if (display.event_fd() < 0) return {};
  const std::int64_t give_up = desc_.clock->now_ns() + flip_poll_limit_ns;
  while (!display.target_ready() && !desc_.events->quit_requested() && desc_.clock->now_ns() < give_up) {
    Result<Wake> wake = desc_.events->wait_until(give_up);
    stats_.count_wakeup();
    if (!wake) return wake.status();
    if (Status failed = event_failure_.take(); !failed) return failed;
  }
  return {};
}

Status FrameLoop::run_frame() {
  if (pacer_.mode() == LoopMode::game) {
    // Let ready fds and signals in without waiting: game mode never sleeps here.
    Result<Wake> wake = desc_.events->wait_until(desc_.clock->now_ns());
    stats_.count_wakeup();
    if (!wake) return wake.status();
    if (Status failed = event_failure_.take(); !failed) return failed;
  }
  if (Status waited = wait_for_target(); !waited) return waited;
  if (desc_.events->quit_requested()) return {};
  Result<display::Target> target = desc_.display->acquire();
  if (!target) return target.status();
  const std::int64_t start_ns = desc_.clock->now_ns();
  const std::int64_t start_cpu_ns = desc_.clock->cpu_ns();
  const Steps steps = pacer_.begin_frame(start_ns);
  if (desc_.input) {
    const FrameInput& input = desc_.input->run(start_ns);
    if (desc_.app.input) desc_.app.input(input, desc_.app.user);
  }
  if (desc_.app.update)
    for (std::int32_t step = 0; step < steps.count; ++step) desc_.app.update(steps.each, desc_.app.user);
  display::PresentDesc present;
  const Status rendered = desc_.app.render(*target, present, desc_.app.user);
  const Status presented = desc_.display->present(present);
  record(*target, start_ns, start_cpu_ns, steps);
  return rendered ? presented : rendered;
}

void FrameLoop::record(const display::Target& target, std::int64_t start_ns, std::int64_t start_cpu_ns, Steps steps) {
  const std::uint64_t missed = desc_.display->timing().missed;
  FrameRecord record;
  record.frame = target.frame;
  record.start_ns = start_ns;
  record.interval_ns = previous_start_ns_ ? start_ns - *previous_start_ns_ : 0;
  record.work_ns = desc_.clock->now_ns() - start_ns;
  record.cpu_ns = desc_.clock->cpu_ns() - start_cpu_ns;
  record.steps = steps.count;
  record.missed = missed - missed_seen_;
  stats_.add(record);
  missed_seen_ = missed;
  previous_start_ns_ = start_ns;
  ++frames_this_run_;
}

Result<LoopEnd> FrameLoop::run() {
  stop_ = false;
  frames_this_run_ = 0;
  for (;;) {
    if (const std::optional<LoopEnd> end = ended()) return *end;
    const Status step = frame_due() ? run_frame() : sleep_until_due();
    if (!step) return step.error();
  }
}

}  // namespace facet::loop
