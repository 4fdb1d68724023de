// The DRM display following its connector (drm_display_desc.h, hotplug): the
// uevent socket beside the card in one epoll fd, a connector that goes away
// and one that returns, perhaps with other modes.
#include <sys/epoll.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <cstring>

#include "backends/display/drm/drm_choice.h"
#include "backends/display/drm/drm_clock.h"
#include "backends/display/drm/drm_display.h"

namespace facet::drm {

namespace {

bool same_mode(const drmModeModeInfo& a, const drmModeModeInfo& b) {
  return a.hdisplay == b.hdisplay && a.vdisplay == b.vdisplay && a.clock == b.clock && a.htotal == b.htotal &&
         a.vtotal == b.vtotal && a.flags == b.flags;
}

bool epoll_watch(int epoll, int fd) {
  epoll_event event{};
  event.events = EPOLLIN;
  event.data.fd = fd;
  return epoll_ctl(epoll, EPOLL_CTL_ADD, fd, &event) == 0;
}

}  // namespace

// Without a uevent socket (no netlink in a container, a seccomp filter) the
// display still follows the connector at each acquire: logged, not failed.
Status DrmDisplay::open_hotplug() {
  Result<UeventSocket> socket = UeventSocket::open();
  if (!socket) {
    log_line(log_, card_.path + ": " + socket.error().message + ": the connector is checked at each frame only");
    return Status::success();
  }
  CardFd epoll(epoll_create1(EPOLL_CLOEXEC));
  if (epoll.get() < 0 || !epoll_watch(epoll.get(), fd()) || !epoll_watch(epoll.get(), socket->fd())) {
    return make_error(ErrorCode::device_unavailable,
                      card_.path + ": epoll for the card and its uevents: " + std::strerror(errno));
  }
  uevents_.emplace(std::move(*socket));
  events_ = std::move(epoll);
  output_.hotplug.uevents = true;
  log_line(log_, card_.path + ": following " + info_.connector + " through the kernel's uevents");
  return Status::success();
}

void DrmDisplay::read_uevents() {
  bool overflowed = false;
  while (const auto message = uevents_->receive(overflowed)) {
    const Result<Uevent> event = parse_uevent(*message);
    if (event && is_card_hotplug(*event, info_.device)) {
      ++output_.hotplug.card_events;
      reprobe_ = true;
    }
  }
  if (overflowed) reprobe_ = true;  // a hotplug may have been among the dropped
}

// probe: after a uevent, the connector is read again in full (the kernel
// probes it, reads its EDID); at each acquire only its state is looked at.
Status DrmDisplay::follow_connector(bool probe) {
  Result<bool> connected = connector_connected(fd(), output_.connector_id);
  if (!connected) return make_error(connected.code(), card_.path + ": " + connected.error().message);
  if (!*connected) {
    if (connected_) lose_connector();
    return Status::success();
  }
  if (connected_ && !probe) return Status::success();
  return connector_returned(probe);
}

// Nothing is shown from here on: the flips queued are forgotten (their
// events, should they come, are passed over) and no buffer is the CRTC's.
void DrmDisplay::lose_connector() {
  if (!connected_) return;
  connected_ = false;
  ready_ = pending_ = front_ = -1;
  flip_ready_ = false;
  unshown_present_ns_ = monotonic_ns();
  ++output_.hotplug.lost;
  log_line(log_,
           card_.path + ": connector " + info_.connector + " is gone: drawing on, showing nothing, until it returns");
}

Status DrmDisplay::connector_returned(bool probe) {
  drmModeConnector* connector = drmModeGetConnector(fd(), output_.connector_id);
  if (connector == nullptr) {
    return make_error(ErrorCode::device_unavailable,
                      card_.path + ": connector " + info_.connector + " cannot be read again: " + std::strerror(errno));
  }
  card_.connector.modes.assign(connector->modes, connector->modes + std::max(connector->count_modes, 0));
  drmModeFreeConnector(connector);
  if (card_.connector.modes.empty()) return Status::success();  // connected, no modes yet: the next uevent
  display::ModeRequest request = display_desc_.mode;
  if (request.kind == display::ModeRequest::Kind::current) request = {};  // what was current is gone with it
  Result<std::size_t> chosen = choose_mode(card_.connector.modes, request);
  if (!chosen) return make_error(chosen.code(), card_.path + " " + info_.connector + ": " + chosen.error().message);
  const drmModeModeInfo mode = card_.connector.modes[*chosen];
  const bool returned = !connected_;
  if (!returned && same_mode(mode, output_.mode)) return Status::success();  // a uevent that changed nothing here
  if (Status taken = take_new_mode(mode); !taken) return taken;
  connected_ = true;
  if (returned) ++output_.hotplug.returned;
  log_line(log_, card_.path + ": connector " + info_.connector + (returned ? " is back" : " changed") + ", mode " +
                     describe_mode(mode) + (probe ? " (uevent)" : ""));
  if (!powered_ && output_.power_off == PowerOff::dpms) return set_dpms(false);
  return Status::success();
}

// The buffers made again where the size changed, and a modeset.
Status DrmDisplay::take_new_mode(const drmModeModeInfo& mode) {
  if (connected_) {
    if (Status settled = settle_flips(); !settled) return settled;
  }
  const bool resized = mode.hdisplay != output_.mode.hdisplay || mode.vdisplay != output_.mode.vdisplay ||
                       fb_width_ != mode.hdisplay || fb_height_ != mode.vdisplay || origin_x_ != 0 || origin_y_ != 0;
  output_.mode = mode;
  output_.modeset = true;
  set_mode_info();
  if (resized) {
    ++output_.hotplug.new_modes;
    ready_ = pending_ = front_ = -1;
    buffers_.clear();
    fb_width_ = mode.hdisplay;
    fb_height_ = mode.vdisplay;
    origin_x_ = origin_y_ = 0;
    if (Status made = create_buffers(display_desc_); !made) return made;
  }
  return set_mode();
}

}  // namespace facet::drm
