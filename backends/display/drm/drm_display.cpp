// The DRM/KMS dumb-buffer display (drm_display.h).
#include "backends/display/drm/drm_display.h"

#include <poll.h>
#include <time.h>
#include <xf86drm.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "backends/display/drm/drm_choice.h"
#include "backends/display/drm/drm_clock.h"

namespace facet::drm {

namespace {

std::int64_t monotonic_ms() { return monotonic_ns() / 1000000; }

bool turned(Rotation rotation) { return rotation == Rotation::cw90 || rotation == Rotation::cw270; }

// ConnectorProperties read from the card, `user` the card's fd.
std::optional<std::string> card_connector_enum(void* user, std::uint32_t connector, const char* name) {
  return card_enum_value(*static_cast<const int*>(user), connector, DRM_MODE_OBJECT_CONNECTOR, name);
}

}  // namespace

Result<std::unique_ptr<DrmDisplay>> DrmDisplay::open(const DrmDisplayDesc& desc) {
  if (Status valid = display::validate_display_desc(desc.display); !valid) return valid.error();
  Result<OpenCard> card = open_card(desc);
  if (!card) return card.error();
  if (Status master = become_master(*card); !master) return master.error();
  std::unique_ptr<DrmDisplay> display(new DrmDisplay(std::move(*card)));
  display->log_ = desc.log;
  display->flip_timeout_ms_ = desc.display.flip_timeout_ms;
  display->output_.power_off = desc.power_off;
  display->display_desc_ = desc.display;
  display->hotplug_ = desc.hotplug;
  if (Status output = display->choose_output(desc); !output) return output.error();
  if (Status path = display->choose_present_path(desc); !path) return path.error();
  if (Status buffers = display->create_buffers(desc.display); !buffers) return buffers.error();
  if (display->output_.modeset) {
    if (Status mode = display->set_mode(); !mode) return mode.error();
  }
  if (desc.hotplug) {
    if (Status hotplug = display->open_hotplug(); !hotplug) return hotplug.error();
  }
  if (desc.vt == vt::VtUse::automatic) {
    vt::VtSessionDesc console_desc;
    console_desc.log = {desc.log.write, desc.log.user};
    Result<std::unique_ptr<vt::VtSession>> console = vt::VtSession::open(console_desc);
    if (!console) return console.error();
    display->console_ = std::move(*console);
  }
  return display;
}

Status DrmDisplay::choose_output(const DrmDisplayDesc& desc) {
  info_.driver = "drm";
  info_.device = card_.node;
  info_.connector = card_.connector.name;
  output_.path = card_.path;
  output_.connector_id = card_.connector.id;
  Result<CrtcChoice> crtc = choose_crtc(card_, log_);
  if (!crtc) return crtc.error();
  output_.crtc = *crtc;
  Result<CrtcState> saved = read_crtc_state(card_, output_.crtc);
  if (!saved) return saved.error();
  saved_ = *saved;
  Result<PrimaryPlane> plane = primary_plane(card_, output_.crtc);
  if (!plane) return plane.error();
  output_.plane_id = plane->id;
  std::string offered;
  for (const std::uint32_t code : plane->formats) offered += " " + format_code_name(code);
  log_line(log_, card_.path + ": the primary plane of CRTC " + std::to_string(output_.crtc.id) + " offers" + offered);
  choose_rotation(desc);
  return choose_mode_and_format(desc.display, plane->formats);
}

void DrmDisplay::choose_rotation(const DrmDisplayDesc& desc) {
  int card_fd = fd();
  const ConnectorProperties card{card_connector_enum, &card_fd};
  const ConnectorProperties& properties = desc.properties.enum_value != nullptr ? desc.properties : card;
  std::string note;
  const OutputRotation rotation =
      output_rotation(properties, output_.connector_id, desc.display.rotation, desc.panel_orientation, note);
  if (!note.empty()) log_line(log_, card_.path + " " + card_.connector.name + ": " + note);
  output_.panel_orientation = rotation.panel;
  info_.rotation = rotation.rotation;
  log_line(log_, card_.path + " " + card_.connector.name + ": panel orientation " +
                     (rotation.panel.empty() ? std::string(desc.panel_orientation ? "none" : "ignored")
                                             : "\"" + rotation.panel + "\"") +
                     ", display.rotation " + std::to_string(rotation_degrees(desc.display.rotation)) +
                     ": drawing turned " + std::to_string(rotation_degrees(info_.rotation)) + " degrees");
}

Status DrmDisplay::keep_current_mode(PixelFormat& wanted) {
  if (!saved_.mode_valid || saved_.framebuffer == 0) {
    return make_error(ErrorCode::unsupported, card_.path + ": mode current, but CRTC " +
                                                  std::to_string(output_.crtc.id) +
                                                  " shows nothing now: use preferred or WxH");
  }
  // A legacy page flip may not change the framebuffer's format
  // (drm_mode_page_flip_ioctl, drm_plane.c): the format found is kept.
  const auto found = static_cast<PixelFormat>(saved_.fb_format);
  if (pixel_format_name(found) == nullptr || saved_.fb_width < saved_.mode.hdisplay + saved_.x ||
      saved_.fb_height < saved_.mode.vdisplay + saved_.y) {
    return make_error(ErrorCode::unsupported,
                      card_.path + ": mode current, but the framebuffer shown (" + format_code_name(saved_.fb_format) +
                          ", " + std::to_string(saved_.fb_width) + "x" + std::to_string(saved_.fb_height) +
                          ") is not one facet can flip to: use preferred or WxH");
  }
  if (wanted != PixelFormat::undefined && wanted != found) {
    return make_error(ErrorCode::unsupported, card_.path + ": mode current keeps the framebuffer's format " +
                                                  format_code_name(saved_.fb_format) + "; format " +
                                                  format_code_name(static_cast<std::uint32_t>(wanted)) +
                                                  " needs a modeset");
  }
  wanted = found;
  output_.mode = saved_.mode;
  fb_width_ = saved_.fb_width;
  fb_height_ = saved_.fb_height;
  origin_x_ = saved_.x;
  origin_y_ = saved_.y;
  return Status::success();
}

Status DrmDisplay::choose_mode_and_format(const display::DisplayDesc& desc, const std::vector<std::uint32_t>& formats) {
  PixelFormat wanted = desc.format;
  if (desc.mode.kind == display::ModeRequest::Kind::current) {
    if (Status kept = keep_current_mode(wanted); !kept) return kept;
  } else {
    log_line(log_, card_.path + " " + card_.connector.name + " lists " + describe_modes(card_.connector.modes));
    Result<std::size_t> chosen = choose_mode(card_.connector.modes, desc.mode);
    if (!chosen) {
      return make_error(chosen.code(), card_.path + " " + card_.connector.name + ": " + chosen.error().message);
    }
    output_.mode = card_.connector.modes[*chosen];
    fb_width_ = output_.mode.hdisplay;
    fb_height_ = output_.mode.vdisplay;
    output_.modeset = true;
  }
  log_line(log_, card_.path + " " + card_.connector.name + ": mode " + describe_mode(output_.mode) +
                     (output_.modeset ? " (modeset)" : " (current: no modeset)"));
  Result<PixelFormat> format = choose_format(formats, wanted);
  if (!format) return make_error(format.code(), card_.path + ": " + format.error().message);
  log_line(log_, card_.path + ": scanning out " + pixel_format_name(*format));
  info_.format = *format;
  info_.present = desc.present;
  set_mode_info();
  return Status::success();
}

void DrmDisplay::set_mode_info() {
  info_.mode_width = output_.mode.hdisplay;
  info_.mode_height = output_.mode.vdisplay;
  info_.width = turned(info_.rotation) ? info_.mode_height : info_.mode_width;
  info_.height = turned(info_.rotation) ? info_.mode_width : info_.mode_height;
  // The mode's exact rate: pixel clock (kHz) over the pixels of a frame.
  const std::uint64_t pixels = std::uint64_t{output_.mode.htotal} * output_.mode.vtotal;
  info_.refresh_mhz =
      pixels == 0 ? 0 : static_cast<std::uint32_t>(std::uint64_t{output_.mode.clock} * 1000000u / pixels);
}

Status DrmDisplay::create_buffers(const display::DisplayDesc& desc) {
  info_.buffer_count = desc.buffers;
  for (std::int32_t i = 0; i < desc.buffers; ++i) {
    Result<std::unique_ptr<DumbBuffer>> buffer = DumbBuffer::create(fd(), fb_width_, fb_height_, info_.format);
    if (!buffer) return make_error(buffer.code(), card_.path + ": " + buffer.error().message);
    info_.bytes_per_buffer = (*buffer)->size();
    output_.framebuffers[i] = (*buffer)->framebuffer();
    buffers_.push_back(std::move(*buffer));
  }
  buffer_frames_.assign(buffers_.size(), 0);
  buffer_acquired_ns_.assign(buffers_.size(), 0);
  shadow_stride_ = info_.width * bytes_per_pixel(info_.format);
  const std::size_t bytes = static_cast<std::size_t>(shadow_stride_) * static_cast<std::size_t>(info_.height);
  shadow_.assign((bytes + 3) / 4, 0u);
  info_.shadow_bytes = shadow_.size() * 4;
  log_line(log_, card_.path + ": " + std::to_string(desc.buffers) + " dumb buffers of " +
                     std::to_string(info_.bytes_per_buffer) + " bytes and a shadow of " +
                     std::to_string(info_.shadow_bytes) + ": " + std::to_string(info_.memory_bytes()) + " bytes");
  return Status::success();
}

bool DrmDisplay::async_flips_wanted(const DrmDisplayDesc& desc) const {
  std::uint64_t async = 0;
  return desc.atomic == AtomicUse::automatic && desc.display.present == display::PresentMode::immediate &&
         drmGetCap(fd(), DRM_CAP_ASYNC_PAGE_FLIP, &async) == 0 && async != 0;
}

Status DrmDisplay::choose_present_path(const DrmDisplayDesc& desc) {
  const std::string& path = card_.path;
  if (desc.atomic == AtomicUse::off) {
    log_line(log_, path + ": atomic off");
  } else if (async_flips_wanted(desc)) {
    // Atomic commits take DRM_MODE_PAGE_FLIP_ASYNC only from Linux 6.8.
    log_line(log_, path + ": present immediate with DRM_CAP_ASYNC_PAGE_FLIP: not atomic");
  } else if (Result<std::unique_ptr<AtomicOutput>> atomic = AtomicOutput::create(
                 fd(), path, AtomicObjects{output_.connector_id, output_.crtc.id, output_.plane_id});
             atomic) {
    atomic_ = std::move(*atomic);
    output_.atomic = true;
    log_line(log_, path + ": presenting with atomic commits (DRM_CLIENT_CAP_ATOMIC)");
    if (desc.display.present == display::PresentMode::immediate) {
      log_line(log_, path + ": present immediate: atomic flips wait for the vblank");
    }
    return Status::success();
  } else if (desc.atomic == AtomicUse::on) {
    return atomic.error();
  } else {
    log_line(log_, atomic.error().message);
  }
  choose_flip_flags(desc.display.present);
  log_line(log_, path + ": presenting with legacy page flips (drmModePageFlip)");
  return Status::success();
}

void DrmDisplay::choose_flip_flags(display::PresentMode present) {
  if (present != display::PresentMode::immediate) return;
  std::uint64_t async = 0;
  if (drmGetCap(fd(), DRM_CAP_ASYNC_PAGE_FLIP, &async) == 0 && async != 0) {
    flip_flags_ |= DRM_MODE_PAGE_FLIP_ASYNC;
  } else {
    log_line(log_, card_.path + ": present immediate: no DRM_CAP_ASYNC_PAGE_FLIP, flips wait for the vblank");
  }
}

Status DrmDisplay::set_mode() {
  Status set = atomic_ ? atomic_->modeset(output_.mode, buffers_[0]->framebuffer()) : set_mode_legacy();
  if (!set) return set;
  front_ = 0;
  return Status::success();
}

Status DrmDisplay::set_mode_legacy() {
  std::uint32_t connector = output_.connector_id;
  drmModeModeInfo mode = output_.mode;
  if (drmModeSetCrtc(fd(), output_.crtc.id, buffers_[0]->framebuffer(), 0, 0, &connector, 1, &mode) != 0) {
    return make_error(ErrorCode::device_unavailable, card_.path + ": drmModeSetCrtc " + describe_mode(mode) +
                                                         " on CRTC " + std::to_string(output_.crtc.id) + ": " +
                                                         std::strerror(errno));
  }
  return Status::success();
}

int DrmDisplay::free_buffer() const {
  for (int i = 0; i < static_cast<int>(buffers_.size()); ++i) {
    if (i != front_ && i != pending_ && i != ready_) return i;
  }
  return -1;
}

bool DrmDisplay::target_ready() const {
  return free_buffer() >= 0 || (info_.present == display::PresentMode::mailbox && ready_ >= 0);
}

Status DrmDisplay::connector_present() {
  Result<bool> connected = connector_connected(fd(), output_.connector_id);
  if (!connected) return make_error(connected.code(), card_.path + ": " + connected.error().message);
  if (!*connected) {
    return make_error(ErrorCode::device_lost,
                      card_.path + ": connector " + info_.connector + " is disconnected: the display is lost");
  }
  return Status::success();
}

Status DrmDisplay::lost_or(Error error) {
  if (Status connected = connector_present(); connected.code() == ErrorCode::device_lost) {
    if (!hotplug_) return connected;
    lose_connector();  // the frame, or the flip awaited, goes nowhere
    return Status::success();
  }
  return error;
}

RotatedOutput DrmDisplay::output_of(int buffer) const {
  const DumbBuffer& dumb = *buffers_[static_cast<std::size_t>(buffer)];
  const std::size_t origin = std::size_t{origin_y_} * dumb.pitch() +
                             std::size_t{origin_x_} * static_cast<std::size_t>(bytes_per_pixel(info_.format));
  return RotatedOutput{{dumb.pixels() + origin, static_cast<std::int32_t>(dumb.pitch()), info_.mode_width,
                        info_.mode_height, info_.format},
                       info_.rotation,
                       info_.width,
                       info_.height};
}

Result<display::Target> DrmDisplay::acquire() {
  FACET_CHECK(acquired_ < 0, "DrmDisplay::acquire twice without a present");
  if (Status connected = hotplug_ ? follow_connector(std::exchange(reprobe_, false)) : connector_present();
      !connected) {
    return connected.error();
  }
  if (!shows_frames()) wait_one_refresh();
  // One flip event may free no buffer: it can start the flip of a frame that
  // waited (the third buffer, or the framebuffer found by `mode current`).
  while (!target_ready()) {
    if (Status waited = wait_for_flip(); !waited) return waited.error();
  }
  // Mailbox: the frame waiting for the queued flip is drawn over by this one.
  acquired_ = free_buffer() >= 0 ? free_buffer() : ready_;
  display::Target target;
  target.cpu.color = ColorSurface{shadow_.data(), shadow_stride_, info_.width, info_.height, info_.format};
  target.cpu.output = output_of(acquired_);
  target.frame = next_frame_;
  target.buffer = acquired_;
  buffer_acquired_ns_[static_cast<std::size_t>(acquired_)] = monotonic_ns();
  return target;
}

Status DrmDisplay::present(const display::PresentDesc& desc) {
  FACET_CHECK(acquired_ >= 0, "DrmDisplay::present without an acquire");
  const int buffer = std::exchange(acquired_, -1);
  if (!shows_frames()) return present_unshown(buffer);
  if (desc.written == display::CpuWritten::color) {
    copy_rotated(output_of(buffer), reinterpret_cast<const std::uint8_t*>(shadow_.data()), shadow_stride_,
                 Rect{0, 0, info_.width, info_.height});
  }
  buffer_frames_[static_cast<std::size_t>(buffer)] = next_frame_++;
  // Mailbox: a frame that waited for the queued flip is replaced, never shown.
  if (std::exchange(ready_, -1) >= 0) ++timing_.dropped;
  if (pending_ >= 0) {
    ready_ = buffer;
  } else if (Status flipped = flip(buffer); !flipped) {
    return flipped;
  }
  ++timing_.presented;
  return Status::success();
}

Status DrmDisplay::flip(int buffer) {
  const std::uint32_t framebuffer = buffers_[static_cast<std::size_t>(buffer)]->framebuffer();
  if (Status queued = atomic_ ? atomic_->flip(framebuffer, this) : queue_flip(framebuffer); !queued) {
    return lost_or(queued.error());
  }
  pending_ = buffer;
  return Status::success();
}

Status DrmDisplay::queue_flip(std::uint32_t framebuffer) {
  if (drmModePageFlip(fd(), output_.crtc.id, framebuffer, flip_flags_, this) != 0) {
    return make_error(ErrorCode::device_unavailable, card_.path + ": drmModePageFlip on CRTC " +
                                                         std::to_string(output_.crtc.id) + ": " + std::strerror(errno));
  }
  return Status::success();
}

void DrmDisplay::page_flip_handler(int /*fd*/, unsigned int sequence, unsigned int seconds, unsigned int microseconds,
                                   void* user) {
  static_cast<DrmDisplay*>(user)->on_flip(sequence, seconds, microseconds);
}

void DrmDisplay::on_flip(unsigned int sequence, unsigned int seconds, unsigned int microseconds) {
  if (pending_ < 0) return;  // a flip queued before the connector went away
  const std::int64_t shown_ns = static_cast<std::int64_t>(seconds) * 1000000000 + std::int64_t{microseconds} * 1000;
  const std::size_t buffer = static_cast<std::size_t>(pending_);
  // Missed: whole refreshes between the earliest the frame could have made
  // (after its acquire and after the previous flip) and the one it made.
  const std::int64_t earliest = std::max(buffer_acquired_ns_[buffer], timing_.last.time_ns);
  const std::int64_t period = info_.refresh_period_ns();
  if (period > 0 && shown_ns > earliest) timing_.missed += static_cast<std::uint64_t>((shown_ns - earliest) / period);
  ++timing_.flips;
  timing_.last = display::Flip{buffer_frames_[buffer], sequence, shown_ns};
  front_ = std::exchange(pending_, -1);
  // A waiting frame goes next, unless mailbox's acquire is drawing over it:
  // then its present flips the newer frame.
  flip_ready_ = ready_ >= 0 && ready_ != acquired_;
}

Status DrmDisplay::dispatch_events() {
  drmEventContext context{};
  context.version = 2;
  context.page_flip_handler = page_flip_handler;
  pollfd readable{fd(), POLLIN, 0};
  while (::poll(&readable, 1, 0) == 1) {
    if (drmHandleEvent(fd(), &context) != 0) {
      return lost_or(
          make_error(ErrorCode::device_unavailable, card_.path + ": drmHandleEvent: " + std::strerror(errno)));
    }
  }
  if (uevents_) read_uevents();
  // Between an acquire and its present the buffers stay: the next acquire re-probes.
  if (reprobe_ && acquired_ < 0) {
    reprobe_ = false;
    if (Status followed = follow_connector(true); !followed) return followed;
  }
  if (!std::exchange(flip_ready_, false)) return Status::success();
  // The frame presented while a flip was queued goes now.
  return flip(std::exchange(ready_, -1));
}

Status DrmDisplay::wait_for_flip() {
  const std::int64_t deadline = monotonic_ms() + flip_timeout_ms_;
  const std::uint64_t flips = timing_.flips;
  while (pending_ >= 0 && timing_.flips == flips) {
    const std::int64_t left = deadline - monotonic_ms();
    pollfd readable{fd(), POLLIN, 0};
    const int ready = left > 0 ? ::poll(&readable, 1, static_cast<int>(left)) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      return lost_or(make_error(ErrorCode::timed_out, card_.path + ": no page-flip event from CRTC " +
                                                          std::to_string(output_.crtc.id) + " within " +
                                                          std::to_string(flip_timeout_ms_) + " ms"));
    }
    if (Status events = dispatch_events(); !events) return events;
  }
  return Status::success();
}

display::FlipTiming DrmDisplay::timing() const {
  display::FlipTiming timing = timing_;
  timing.pending = (pending_ >= 0 ? 1 : 0) + (ready_ >= 0 ? 1 : 0);
  return timing;
}

void DrmDisplay::restore_crtc() {
  std::uint32_t connector = output_.connector_id;
  const bool put_back = saved_.mode_valid && saved_.framebuffer != 0;
  const int result = put_back ? drmModeSetCrtc(fd(), output_.crtc.id, saved_.framebuffer, saved_.x, saved_.y,
                                               &connector, 1, &saved_.mode)
                              : drmModeSetCrtc(fd(), output_.crtc.id, 0, 0, 0, nullptr, 0, nullptr);
  if (result != 0) {
    log_line(log_, card_.path + ": putting CRTC " + std::to_string(output_.crtc.id) +
                       " back as it was found failed: " + std::strerror(errno));
  }
}

DrmDisplay::~DrmDisplay() {
  if (!powered_) {
    if (Status on = set_power(true); !on) log_line(log_, on.message());
  }
  ready_ = -1;
  if (pending_ >= 0) {
    if (Status waited = wait_for_flip(); !waited) log_line(log_, waited.message());
  }
  if (!buffers_.empty()) restore_crtc();
}

}  // namespace facet::drm
