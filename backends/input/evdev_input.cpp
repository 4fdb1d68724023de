// The pool of evdev devices, their fds in the frame loop, and hotplug (evdev_input.h).
#include "backends/input/evdev_input.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace facet::evdev {
namespace {

bool is_event_node_name(std::string_view name) {
  if (name.size() <= 5 || name.substr(0, 5) != "event") return false;
  return std::all_of(name.begin() + 5, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// eventN names in numeric order: event2 before event10.
std::vector<std::string> event_nodes(const std::string& folder) {
  std::vector<std::string> names;
  if (DIR* directory = ::opendir(folder.c_str())) {
    while (const dirent* entry = ::readdir(directory))
      if (is_event_node_name(entry->d_name)) names.emplace_back(entry->d_name);
    ::closedir(directory);
  }
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return std::strtoul(a.c_str() + 5, nullptr, 10) < std::strtoul(b.c_str() + 5, nullptr, 10);
  });
  for (std::string& name : names) name = folder + "/" + name;
  return names;
}

bool worth_retrying(ErrorCode code) {
  return code == ErrorCode::device_unavailable || code == ErrorCode::file_not_found;
}

}  // namespace

EvdevInput::EvdevInput(const EvdevInputDesc& desc, loop::EventSource& loop, input::InputQueue& queue)
    : desc_(desc), loop_(loop), queue_(queue) {
  for (Place& place : places_) place.owner = this;
}

Result<std::unique_ptr<EvdevInput>> EvdevInput::create(const EvdevInputDesc& desc, loop::EventSource& loop,
                                                       input::InputQueue& queue) {
  if (desc.touch.logical_width <= 0 || desc.touch.logical_height <= 0)
    return Error{ErrorCode::invalid_argument, "evdev input needs the display's logical size for touches, got " +
                                                  std::to_string(desc.touch.logical_width) + "x" +
                                                  std::to_string(desc.touch.logical_height)};
  std::unique_ptr<EvdevInput> input(new EvdevInput(desc, loop, queue));
  if (desc.hotplug) input->start_hotplug();
  input->open_present_devices();
  return input;
}

EvdevInput::~EvdevInput() {
  for (Place& place : places_) {
    if (place.watch >= 0) loop_.remove_fd(place.watch);
  }
  if (hotplug_watch_id_ >= 0) loop_.remove_fd(hotplug_watch_id_);
  if (retry_watch_id_ >= 0) loop_.remove_fd(retry_watch_id_);
}

void EvdevInput::log(const std::string& line) const {
  const std::string text = "input: " + line;
  if (desc_.log.write != nullptr) {
    desc_.log.write(desc_.log.user, text);
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
}

// Hotplug first, so that a node made between the listing and the watch is
// not missed (opening one twice is refused by is_open).
void EvdevInput::start_hotplug() {
  auto watch = HotplugWatch::open(desc_.input_dir);
  auto timer = RetryTimer::open();
  if (!watch || !timer) {
    log("no hotplug: " + (watch ? timer.error().message : watch.error().message));
    return;
  }
  hotplug_.emplace(std::move(*watch));
  retry_timer_.emplace(std::move(*timer));
  auto watch_id = loop_.add_fd(hotplug_->fd(), loop::fd_readable, on_hotplug_ready, this);
  auto retry_id = loop_.add_fd(retry_timer_->fd(), loop::fd_readable, on_retry_ready, this);
  if (!watch_id || !retry_id) {
    log("no hotplug: " + (watch_id ? retry_id.error().message : watch_id.error().message));
    if (watch_id) loop_.remove_fd(*watch_id);
    if (retry_id) loop_.remove_fd(*retry_id);
    hotplug_.reset();
    retry_timer_.reset();
    return;
  }
  hotplug_watch_id_ = *watch_id;
  retry_watch_id_ = *retry_id;
}

void EvdevInput::open_present_devices() {
  if (!desc_.devices.empty()) {
    try_listed_devices(Attempt::first);
  } else {
    for (const std::string& path : event_nodes(desc_.input_dir)) try_open(path, Attempt::first);
  }
  arm_retry_timer();
}

void EvdevInput::try_listed_devices(Attempt attempt) {
  for (const std::string& path : desc_.devices)
    if (!is_open(path)) try_open(path, attempt);
}

// The same node is not opened twice, by its path or by another name for it
// (a by-path link): the device numbers decide.
bool EvdevInput::is_open(const std::string& path) const {
  struct stat node {};
  const bool has_number = ::stat(path.c_str(), &node) == 0 && S_ISCHR(node.st_mode);
  for (const Place& place : places_) {
    if (place.device == nullptr || place.device->closed()) continue;
    if (place.device->path() == path || (has_number && place.device->node() == node.st_rdev)) return true;
  }
  return false;
}

EvdevInput::Place* EvdevInput::free_place() {
  for (Place& place : places_)
    if (place.device == nullptr) return &place;
  return nullptr;
}

// A first attempt reports its failure at once; a hotplug retry only on its
// last try (before it, udev may still be setting the node up).
void EvdevInput::try_open(const std::string& path, Attempt attempt) {
  if (is_open(path)) {
    backoff_.cancel(path);
    return;
  }
  Place* place = free_place();
  if (place == nullptr) {
    log(path + ": not read: " + std::to_string(max_devices) + " input devices are open already");
    return;
  }
  EvdevDeviceDesc device;
  device.path = path;
  device.index = std::uint8_t(place - places_.data());
  device.grab = desc_.grab;
  device.touch = desc_.touch;
  device.udev_data_dir = desc_.udev_data_dir;
  device.actions = desc_.actions;
  auto opened = EvdevDevice::open(device, queue_);
  if (!opened) {
    const bool retry = hotplug_.has_value() && worth_retrying(opened.code()) && attempt != Attempt::last_retry;
    if (attempt != Attempt::retry || !retry) log(opened.error().message);
    if (retry) backoff_.schedule(path, monotonic_now_ns());
    return;
  }
  backoff_.cancel(path);
  auto watch = loop_.add_fd((*opened)->fd(), loop::fd_readable, on_device_ready, place);
  if (!watch) {
    log(path + ": not read: " + watch.error().message);
    return;
  }
  place->device = std::move(*opened);
  place->watch = *watch;
  log(place->device->summary() + ", device " + std::to_string(device.index));
}

void EvdevInput::on_device_ready(int, std::uint32_t, void* user) {
  Place& place = *static_cast<Place*>(user);
  place.owner->read_device(place);
}

void EvdevInput::read_device(Place& place) {
  if (place.device == nullptr || place.device->closed()) return;
  const PumpResult read = place.device->read(max_events_per_wake);
  if (!read.ended) return;
  end_device(place, read.error == ENODEV ? "removed" : std::string("read failed: ") + std::strerror(read.error));
}

// Its contacts are cancelled already (pump_events), or are here; its place is
// free once the queue has taken their ends.
void EvdevInput::end_device(Place& place, const std::string& why) {
  if (place.watch >= 0) loop_.remove_fd(place.watch);
  place.watch = -1;
  place.device->translator().cancel_all();
  log(place.device->path() + ": " + why);
  place.device->close();
  release_if_done(place);
}

void EvdevInput::release_if_done(Place& place) {
  if (place.device != nullptr && place.device->closed() && place.device->translator().flush_pending())
    place.device.reset();
}

void EvdevInput::flush_pending() {
  for (Place& place : places_) {
    if (place.device == nullptr) continue;
    place.device->translator().flush_pending();
    release_if_done(place);
  }
}

void EvdevInput::on_hotplug_ready(int, std::uint32_t, void* user) {
  auto& input = *static_cast<EvdevInput*>(user);
  input.hotplug_->read(on_node_change, &input);
  input.arm_retry_timer();
}

void EvdevInput::on_node_change(NodeChange change, const char* name, void* user) {
  static_cast<EvdevInput*>(user)->node_changed(change, name);
}

// With a list, any change may be a listed node (or the link udev makes to
// it) arriving: the listed nodes not open are tried again. Without one, the
// eventN named.
void EvdevInput::node_changed(NodeChange change, const std::string& name) {
  if (!desc_.devices.empty()) {
    if (change != NodeChange::removed) try_listed_devices(Attempt::retry);
    return;
  }
  if (name.empty()) {  // the inotify queue overflowed: look at every node
    for (const std::string& path : event_nodes(desc_.input_dir)) try_open(path, Attempt::retry);
    return;
  }
  if (!is_event_node_name(name)) return;
  const std::string path = desc_.input_dir + "/" + name;
  if (change == NodeChange::removed) {
    backoff_.cancel(path);
    for (Place& place : places_)
      if (place.device != nullptr && !place.device->closed() && place.device->path() == path)
        end_device(place, "node deleted");
    return;
  }
  if (change == NodeChange::changed && backoff_.waiting(path)) {
    backoff_.hurry(path, monotonic_now_ns());
    run_due_retries();
    return;
  }
  try_open(path, Attempt::retry);
}

void EvdevInput::on_retry_ready(int, std::uint32_t, void* user) {
  auto& input = *static_cast<EvdevInput*>(user);
  input.retry_timer_->acknowledge();
  input.run_due_retries();
  input.arm_retry_timer();
}

void EvdevInput::run_due_retries() {
  bool last = false;
  while (auto path = backoff_.take_due(monotonic_now_ns(), last))
    try_open(*path, last ? Attempt::last_retry : Attempt::retry);
}

void EvdevInput::arm_retry_timer() {
  if (retry_timer_) retry_timer_->arm(backoff_.next_due());
}

Status EvdevInput::set_touch_target(const TouchTarget& target) {
  if (target.logical_width <= 0 || target.logical_height <= 0)
    return Error{ErrorCode::invalid_argument, "evdev input needs the display's logical size for touches"};
  desc_.touch = target;
  FirstFailure failure;
  for (Place& place : places_)
    if (place.device != nullptr) failure.keep(place.device->retarget(target));
  return failure.take();
}

std::vector<EvdevDeviceInfo> EvdevInput::devices() const {
  std::vector<EvdevDeviceInfo> infos;
  for (std::size_t i = 0; i < places_.size(); ++i) {
    const auto& device = places_[i].device;
    if (device == nullptr || device->closed()) continue;
    infos.push_back({device->path(), device->name(), device->device_class().kind, std::uint8_t(i)});
  }
  return infos;
}

std::size_t EvdevInput::open_count() const { return devices().size(); }

}  // namespace facet::evdev
