// The configuration's GPIO lines in the frame loop (gpio_input.h).
#include "backends/gpio/gpio_input.h"

#include <sys/timerfd.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>

#include "backends/gpio/chip_watch.h"
#include "backends/gpio/line_plan.h"
#include "backends/gpio/line_state.h"

namespace facet::gpio {
namespace {

// Edge events read at once, and reads in one callback, so that a line that
// chatters cannot hold the frame thread.
constexpr std::size_t events_per_read = 32;
constexpr int reads_per_wake = 8;

std::int64_t monotonic_ns() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return std::int64_t{now.tv_sec} * 1000000000 + now.tv_nsec;
}

void log_to_stderr(config::LogLevel, const std::string& message, void*) {
  std::fprintf(stderr, "facet: gpio: %s\n", message.c_str());
}

// Where a requested offset's edges go: the entry of gpio.lines and which of its lines.
struct Route {
  std::uint32_t offset = 0;
  std::size_t line = 0;
  std::size_t which = 0;
};

}  // namespace

struct GpioInput::State {
  struct ChipState {
    State* owner = nullptr;
    ChipLines lines;
    EventTarget target;
    std::unique_ptr<Chip> chip;
    std::unique_ptr<LineRequest> request;
    std::int32_t watch = -1;
    bool announced_missing = false;
    std::vector<Route> routes;
  };

  GpioInputDesc desc;
  std::vector<config::GpioLine> lines;
  std::vector<LineState> states;  // one an entry of gpio.lines
  std::vector<std::unique_ptr<ChipState>> chips;
  std::optional<ChipWatch> node_watch;
  std::int32_t node_watch_id = -1;
  UniqueFd debounce_timer;
  std::int32_t debounce_timer_id = -1;

  void log(config::LogLevel level, const std::string& message) const {
    if (desc.log_level == config::LogLevel::off || level > desc.log_level) return;
    (desc.log != nullptr ? desc.log : log_to_stderr)(level, message, desc.log_user);
  }
  void attach(ChipState& chip);
  void detach(ChipState& chip, const std::string& why);
  void found_chip_missing(ChipState& chip, const std::string& why);
  void find_output_values(Chip& chip, const ChipPlan& plan);
  void take_output_values(ChipPlan& plan) const;
  Status start_lines(ChipState& chip, const ChipPlan& plan);
  void read_events(ChipState& chip, std::uint32_t ready);
  void dispatch(ChipState& chip, const EdgeEvent& event);
  void arm_debounce_timer();
  void expire_debounce();
  void read_node_changes();
  Status watch_nodes();
  Status start_debounce_timer();
  static void on_request_ready(int fd, std::uint32_t ready, void* user);
  static void on_debounce_timer(int fd, std::uint32_t ready, void* user);
  static void on_node_change(int fd, std::uint32_t ready, void* user);
};

void GpioInput::State::on_request_ready(int, std::uint32_t ready, void* user) {
  auto* chip = static_cast<ChipState*>(user);
  chip->owner->read_events(*chip, ready);
}

void GpioInput::State::on_debounce_timer(int fd, std::uint32_t, void* user) {
  std::uint64_t expirations = 0;
  if (::read(fd, &expirations, sizeof expirations) < 0 && errno != EAGAIN) return;
  static_cast<State*>(user)->expire_debounce();
}

void GpioInput::State::on_node_change(int, std::uint32_t, void* user) {
  static_cast<State*>(user)->read_node_changes();
}

void GpioInput::State::found_chip_missing(ChipState& chip, const std::string& why) {
  // Warned once; each retry after it (a gpiochip node came or changed) is a debug line.
  if (chip.announced_missing) return log(config::LogLevel::debug, "still waiting: " + why);
  log(config::LogLevel::warn,
      why + "; its " + std::to_string(chip.lines.config_indices.size()) + " lines are requested when it appears");
  chip.announced_missing = true;
}

// A LED's value before facet drives it, read once through an as-is request
// (which changes neither direction nor value), to put back on exit.
void GpioInput::State::find_output_values(Chip& chip, const ChipPlan& plan) {
  LineRequestDesc probe{desc.consumer, {}};
  for (const PlannedLine& line : plan.lines) {
    if (states[line.config_index].role() != config::GpioRole::led || states[line.config_index].has_found_value())
      continue;
    LineSettings as_is;
    as_is.direction = LineDirection::as_is;
    as_is.active_low = lines[line.config_index].active_low;
    probe.lines.push_back(LineConfig{line.offsets[0], as_is});
  }
  if (probe.lines.empty()) return;
  auto request = chip.request_lines(probe);
  for (const PlannedLine& line : plan.lines) {
    if (states[line.config_index].role() != config::GpioRole::led || states[line.config_index].has_found_value())
      continue;
    auto value = request ? (*request)->get_value(line.offsets[0]) : Result<bool>(request.error());
    if (!value)
      log(config::LogLevel::warn,
          "LED \"" + lines[line.config_index].name + "\": its value is not put back on exit: " + value.error().message);
    states[line.config_index].set_found_value(value ? *value : false);
  }
}

// The LEDs are requested at the value wanted: as found, or as set while their chip was away.
void GpioInput::State::take_output_values(ChipPlan& plan) const {
  for (const PlannedLine& planned : plan.lines) {
    if (states[planned.config_index].role() != config::GpioRole::led) continue;
    for (LineConfig& line : plan.request.lines)
      if (line.offset == planned.offsets[0]) line.settings.output_value = states[planned.config_index].wanted_value();
  }
}

Status GpioInput::State::start_lines(ChipState& chip, const ChipPlan& plan) {
  chip.routes.clear();
  for (const PlannedLine& line : plan.lines) {
    LineState& state = states[line.config_index];
    state.set_planned(line);
    if (Status started = state.start(*chip.request); !started) return started;
    for (std::size_t which = 0; which < line.count; ++which)
      chip.routes.push_back(Route{line.offsets[which], line.config_index, which});
  }
  return {};
}

void GpioInput::State::attach(ChipState& chip) {
  auto opened = open_chip(desc.api, chip.lines.chip);
  if (!opened) return found_chip_missing(chip, "chip \"" + chip.lines.chip + "\": " + opened.error().message);
  Chip& found = **opened;
  auto plan = plan_chip(
      lines, chip.lines, found.info().num_lines, [&](std::string_view name) { return found.find_line(name); },
      desc.consumer);
  if (!plan) return found_chip_missing(chip, plan.error().message);
  find_output_values(found, *plan);
  take_output_values(*plan);
  auto request = found.request_lines(plan->request);
  if (!request) return found_chip_missing(chip, request.error().message);
  chip.request = std::move(*request);
  Status started = start_lines(chip, *plan);
  if (started) started = start_debounce_timer();
  if (started && chip.request->fd() >= 0) {
    auto id = desc.events->add_fd(chip.request->fd(), loop::fd_readable, on_request_ready, &chip);
    if (id) chip.watch = *id;
    else started = id.error();
  }
  if (!started) {
    chip.request.reset();
    return found_chip_missing(chip, "chip \"" + chip.lines.chip + "\": " + started.message());
  }
  chip.chip = std::move(*opened);
  if (chip.announced_missing)
    log(config::LogLevel::info,
        "chip \"" + chip.lines.chip + "\" (" + chip.chip->info().name + ") is here: its lines are requested");
  chip.announced_missing = false;
}

void GpioInput::State::detach(ChipState& chip, const std::string& why) {
  if (chip.watch >= 0) desc.events->remove_fd(chip.watch);
  chip.watch = -1;
  const std::int64_t now = monotonic_ns();
  for (std::size_t index : chip.lines.config_indices) states[index].release(now, chip.target);
  chip.request.reset();
  chip.chip.reset();
  chip.routes.clear();
  found_chip_missing(chip, "chip \"" + chip.lines.chip + "\": " + why);
}

void GpioInput::State::dispatch(ChipState& chip, const EdgeEvent& event) {
  for (const Route& route : chip.routes)
    if (route.offset == event.offset) states[route.line].edge(event, route.which, chip.target);
}

void GpioInput::State::read_events(ChipState& chip, std::uint32_t ready) {
  std::array<EdgeEvent, events_per_read> events{};
  for (int round = 0; round < reads_per_wake && chip.request; ++round) {
    auto got = chip.request->read_edge_events(events);
    if (!got) return detach(chip, got.error().message);
    for (std::size_t i = 0; i < *got; ++i) dispatch(chip, events[i]);
    if (*got < events.size()) break;
  }
  // The chip is gone: the kernel says so on poll (POLLHUP | POLLERR, gpiolib-cdev.c's linereq_poll).
  if (chip.request && (ready & loop::fd_hangup) != 0) detach(chip, "its line request hung up (chip removed?)");
  arm_debounce_timer();
}

// The timer of the software debounce, made when a line first needs it.
Status GpioInput::State::start_debounce_timer() {
  if (debounce_timer) return {};
  bool needed = false;
  for (const LineState& state : states) needed = needed || state.software_debounce();
  if (!needed) return {};
  debounce_timer.reset(::timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC));
  if (!debounce_timer)
    return make_error(ErrorCode::device_unavailable, std::string("timerfd_create: ") + std::strerror(errno));
  auto id = desc.events->add_fd(debounce_timer.get(), loop::fd_readable, on_debounce_timer, this);
  if (!id) {
    debounce_timer.reset();
    return id.error();
  }
  debounce_timer_id = *id;
  return {};
}

// Without the watch a chip that comes later is not seen: a warning, not an error.
Status GpioInput::State::watch_nodes() {
  auto watch = ChipWatch::create(desc.dev_dir);
  if (!watch) {
    log(config::LogLevel::warn, watch.error().message + ": chips that appear later are not seen");
    return {};
  }
  node_watch.emplace(std::move(*watch));
  auto id = desc.events->add_fd(node_watch->fd(), loop::fd_readable, on_node_change, this);
  if (!id) return id.error();
  node_watch_id = *id;
  return {};
}

void GpioInput::State::arm_debounce_timer() {
  if (!debounce_timer) return;
  std::optional<std::int64_t> next;
  for (const LineState& state : states)
    if (auto due = state.deadline(); due && (!next || *due < *next)) next = due;
  itimerspec when{};
  if (next) {
    // 0 would disarm the timer: a deadline at the epoch is due now anyway.
    const std::int64_t at = *next > 0 ? *next : 1;
    when.it_value.tv_sec = at / 1000000000;
    when.it_value.tv_nsec = at % 1000000000;
  }
  ::timerfd_settime(debounce_timer.get(), TFD_TIMER_ABSTIME, &when, nullptr);
}

void GpioInput::State::expire_debounce() {
  const std::int64_t now = monotonic_ns();
  for (const auto& chip : chips)
    if (chip->request)
      for (std::size_t index : chip->lines.config_indices) states[index].expire(now, chip->target);
  arm_debounce_timer();
}

void GpioInput::State::read_node_changes() {
  bool appeared = false;
  for (const ChipNodeChange& change : node_watch->read_changes()) {
    appeared = appeared || !change.removed;
    if (!change.removed) continue;
    for (const auto& chip : chips)
      if (chip->chip && chip->chip->info().name == change.name) detach(*chip, "/dev/" + change.name + " was removed");
  }
  if (appeared)
    for (const auto& chip : chips)
      if (!chip->request) attach(*chip);
}

namespace {

Status check_desc(const GpioInputDesc& desc) {
  if (desc.queue == nullptr || desc.actions == nullptr || desc.events == nullptr)
    return make_error(ErrorCode::invalid_argument, "GpioInputDesc: queue, actions and events are required");
  return {};
}

Result<std::int16_t> action_of(const config::GpioLine& line, std::size_t index, input::ActionMap& actions) {
  if (line.role == config::GpioRole::led || line.action.empty()) return input::no_action;
  auto action = actions.intern(line.action);
  if (!action)
    return make_error(action.error().code, "gpio.lines/" + std::to_string(index) + ": " + action.error().message);
  return *action;
}

}  // namespace

Result<std::unique_ptr<GpioInput>> GpioInput::create(const std::vector<config::GpioLine>& lines,
                                                     const GpioInputDesc& desc) {
  if (Status bad = check_desc(desc); !bad) return bad.error();
  auto state = std::make_unique<State>();
  state->desc = desc;
  state->lines = lines;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto action = action_of(lines[i], i, *desc.actions);
    if (!action) return action.error();
    state->states.emplace_back(lines[i], *action);
  }
  std::unique_ptr<GpioInput> input(new GpioInput(std::move(state)));
  State& s = *input->state_;
  if (Status watching = s.watch_nodes(); !watching) return watching.error();
  for (const ChipLines& chip_lines : group_by_chip(lines)) {
    auto chip = std::make_unique<State::ChipState>();
    chip->owner = &s;
    chip->lines = chip_lines;
    chip->target = EventTarget{desc.queue, static_cast<std::uint8_t>(s.chips.size())};
    s.chips.push_back(std::move(chip));
  }
  input->retry();
  return input;
}

GpioInput::GpioInput(std::unique_ptr<State> state) : state_(std::move(state)) {}

GpioInput::~GpioInput() {
  State& s = *state_;
  for (const auto& chip : s.chips) {
    if (!chip->request) continue;
    // LEDs and enables as they were found (GPIO_V2_LINE_SET_VALUES_IOCTL /
    // gpiod_line_set_value), then the lines released.
    for (std::size_t index : chip->lines.config_indices) {
      const LineState& line = s.states[index];
      if (line.role() == config::GpioRole::led && line.has_found_value())
        if (Status put = chip->request->set_value(line.planned().offsets[0], line.found_value()); !put)
          s.log(config::LogLevel::warn, "LED \"" + line.name() + "\" not put back: " + put.message());
    }
    if (chip->watch >= 0) s.desc.events->remove_fd(chip->watch);
  }
  if (s.debounce_timer_id >= 0) s.desc.events->remove_fd(s.debounce_timer_id);
  if (s.node_watch_id >= 0) s.desc.events->remove_fd(s.node_watch_id);
}

namespace {

template <class States>
auto find_led(States& states, std::string_view name) -> decltype(&states[0]) {
  for (auto& state : states)
    if (state.role() == config::GpioRole::led && state.name() == name) return &state;
  return nullptr;
}

}  // namespace

Status GpioInput::set_output(std::string_view name, bool on) {
  State& s = *state_;
  LineState* led = find_led(s.states, name);
  if (led == nullptr) return make_error(ErrorCode::invalid_argument, "no GPIO LED named \"" + std::string(name) + "\"");
  led->set_wanted_value(on);
  for (const auto& chip : s.chips) {
    const auto& indices = chip->lines.config_indices;
    if (std::find(indices.begin(), indices.end(), std::size_t(led - s.states.data())) == indices.end()) continue;
    if (!chip->request)
      return make_error(ErrorCode::device_unavailable, "GPIO LED \"" + std::string(name) + "\": chip \"" +
                                                           chip->lines.chip + "\" is not there; set when it comes");
    return chip->request->set_value(led->planned().offsets[0], on);
  }
  return {};
}

Result<bool> GpioInput::output(std::string_view name) const {
  const LineState* led = find_led(state_->states, name);
  if (led == nullptr) return make_error(ErrorCode::invalid_argument, "no GPIO LED named \"" + std::string(name) + "\"");
  return led->wanted_value();
}

std::size_t GpioInput::chip_count() const { return state_->chips.size(); }

std::size_t GpioInput::chips_ready() const {
  std::size_t ready = 0;
  for (const auto& chip : state_->chips) ready += chip->request ? 1 : 0;
  return ready;
}

void GpioInput::retry() {
  for (const auto& chip : state_->chips)
    if (!chip->request) state_->attach(*chip);
}

}  // namespace facet::gpio
