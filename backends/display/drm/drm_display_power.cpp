// The DRM display's power (drm_display.h): DPMS off and on, black frames
// where DPMS is refused, and frames presented while nothing is shown.
#include <time.h>
#include <xf86drm.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "backends/display/drm/drm_atomic_properties.h"
#include "backends/display/drm/drm_clock.h"
#include "backends/display/drm/drm_display.h"

namespace facet::drm {

namespace {

// The pace of frames nobody sees where the mode gives no rate: 60 Hz.
constexpr std::int64_t unknown_refresh_ns = 16'666'667;

}  // namespace

Status DrmDisplay::set_power(bool on) {
  if (on == powered_) return Status::success();
  if (on) {
    powered_ = true;
    if (std::exchange(black_due_, false) || output_.power_off == PowerOff::black) return Status::success();
    // Without master or connector, resume() or the connector's return modesets with the CRTC active.
    return suspended_ || !connected_ ? Status::success() : set_dpms(true);
  }
  if (Status settled = settle_flips(); !settled) return settled;
  powered_ = false;
  unshown_present_ns_ = monotonic_ns();
  // resume() or the connector's return turns DPMS off after their modeset.
  if (suspended_ || !connected_) {
    black_due_ = output_.power_off == PowerOff::black;
    return Status::success();
  }
  if (output_.power_off == PowerOff::dpms) {
    const Status dpms = set_dpms(false);
    if (dpms) return dpms;
    log_line(log_, dpms.message() + ": black frames instead");
    output_.power_off = PowerOff::black;
  }
  // Black: now where a buffer is free, else at the present of the frame acquired.
  black_due_ = true;
  const int free = free_buffer();
  if (free < 0) return Status::success();
  buffer_frames_[static_cast<std::size_t>(free)] = 0;  // no frame of the application's
  return show_black(free);
}

Status DrmDisplay::suspend() {
  if (suspended_) return Status::success();
  if (Status settled = settle_flips(); !settled) return settled;
  suspended_ = true;
  unshown_present_ns_ = monotonic_ns();
  if (drmDropMaster(fd()) != 0) {
    return make_error(ErrorCode::device_unavailable, card_.path + ": drmDropMaster: " + std::strerror(errno));
  }
  log_line(log_, card_.path + ": DRM master dropped (another VT in front)");
  return Status::success();
}

Status DrmDisplay::resume() {
  if (!suspended_) return Status::success();
  if (Status master = become_master(card_); !master) return master;
  suspended_ = false;
  front_ = -1;
  log_line(log_, card_.path + ": DRM master again: modeset");
  if (!connected_) return Status::success();  // the mode is set when the connector returns
  if (Status mode = set_mode(); !mode) return mode;
  if (!powered_ && output_.power_off == PowerOff::dpms) return set_dpms(false);
  return Status::success();
}

// No frame waits and no flip is queued: what an inactive CRTC needs.
Status DrmDisplay::settle_flips() {
  if (ready_ >= 0 && ready_ != acquired_) {
    ready_ = -1;
    ++timing_.dropped;
  }
  while (pending_ >= 0) {
    if (Status waited = wait_for_flip(); !waited) return waited;
  }
  return Status::success();
}

Status DrmDisplay::set_dpms(bool on) {
  Status set = atomic_ ? atomic_->set_active(on) : set_dpms_legacy(on);
  if (set) log_line(log_, card_.path + " " + card_.connector.name + ": DPMS " + (on ? "on" : "off"));
  return set;
}

// The connector's "DPMS" property (drm_connector.c: every connector has one),
// which atomic drivers turn into the CRTC's ACTIVE.
Status DrmDisplay::set_dpms_legacy(bool on) {
  Result<std::vector<NamedProperty>> properties =
      read_object_properties(fd(), output_.connector_id, DRM_MODE_OBJECT_CONNECTOR);
  if (!properties) return make_error(properties.code(), card_.path + ": " + properties.error().message);
  for (const NamedProperty& property : *properties) {
    if (property.name != "DPMS") continue;
    if (drmModeConnectorSetProperty(fd(), output_.connector_id, property.id,
                                    on ? DRM_MODE_DPMS_ON : DRM_MODE_DPMS_OFF) != 0) {
      return make_error(ErrorCode::device_unavailable, card_.path + ": DPMS " + (on ? "on" : "off") + " on connector " +
                                                           info_.connector + ": " + std::strerror(errno));
    }
    return Status::success();
  }
  return make_error(ErrorCode::unsupported, card_.path + ": connector " + info_.connector + " has no DPMS property");
}

Status DrmDisplay::show_black(int buffer) {
  const DumbBuffer& dumb = *buffers_[static_cast<std::size_t>(buffer)];
  // Zero is black in every format facet scans out.
  std::memset(dumb.pixels(), 0, dumb.size());
  black_due_ = false;
  return flip(buffer);
}

// Nothing paces frames that are not shown but this: one a refresh.
void DrmDisplay::wait_one_refresh() {
  const std::int64_t period = info_.refresh_period_ns() > 0 ? info_.refresh_period_ns() : unknown_refresh_ns;
  const std::int64_t due = unshown_present_ns_ + period;
  const timespec until{static_cast<time_t>(due / 1000000000), static_cast<long>(due % 1000000000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
  }
}

Status DrmDisplay::present_unshown(int buffer) {
  buffer_frames_[static_cast<std::size_t>(buffer)] = next_frame_++;
  unshown_present_ns_ = monotonic_ns();
  ++timing_.presented;
  if (black_due_) return show_black(buffer);
  ++timing_.dropped;
  return Status::success();
}

}  // namespace facet::drm
