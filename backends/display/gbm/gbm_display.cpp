// The DRM/KMS display through GBM and EGL (gbm_display.h).
#include "backends/display/gbm/gbm_display.h"

#include <poll.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "backends/display/drm/drm_choice.h"
#include "runtime/core/check.h"
#include "runtime/loop/clock.h"

namespace facet::gbm {
namespace {

std::int64_t monotonic_ns() { return loop::SteadyClock{}.now_ns(); }

bool turned(Rotation rotation) { return rotation == Rotation::cw90 || rotation == Rotation::cw270; }

// The formats GBM scans out and the GLES2 backend draws (its 565 dither is
// the software backend's), in the order an undefined format takes them.
bool renderable(PixelFormat format) { return format == PixelFormat::xrgb8888 || format == PixelFormat::rgb565; }

}  // namespace

Result<std::unique_ptr<GbmDisplay>> GbmDisplay::open(const drm::DrmDisplayDesc& desc) {
  if (Status valid = display::validate_display_desc(desc.display); !valid) return valid.error();
  Result<drm::OpenCard> card = drm::open_card(desc);
  if (!card) return card.error();
  if (Status master = drm::become_master(*card); !master) return master.error();
  std::unique_ptr<GbmDisplay> display(new GbmDisplay(std::move(*card)));
  display->log_ = desc.log;
  display->flip_timeout_ms_ = desc.display.flip_timeout_ms;
  if (Status output = display->choose_output(desc); !output) return output.error();
  if (Status surface = display->create_surface(); !surface) return surface.error();
  return display;
}

Status GbmDisplay::choose_output(const drm::DrmDisplayDesc& desc) {
  info_.driver = "gbm";
  info_.device = card_.node;
  info_.connector = card_.connector.name;
  info_.target = display::TargetKind::egl;
  output_.connector_id = card_.connector.id;
  Result<drm::CrtcChoice> crtc = drm::choose_crtc(card_, log_);
  if (!crtc) return crtc.error();
  output_.crtc = *crtc;
  Result<drm::CrtcState> saved = drm::read_crtc_state(card_, output_.crtc);
  if (!saved) return saved.error();
  saved_ = *saved;
  Result<drm::PrimaryPlane> plane = drm::primary_plane(card_, output_.crtc);
  if (!plane) return plane.error();
  if (desc.display.present != display::PresentMode::vsync)
    drm::log_line(log_, card_.path + ": present " + display::present_mode_name(desc.display.present) +
                            ": GBM presents vsync, a flip at a time");
  return choose_mode_and_format(desc.display, *plane);
}

// The mode as the DRM display chooses it (`current`: the CRTC's mode now,
// set again with the GBM buffer), then the format.
Status GbmDisplay::choose_mode_and_format(const display::DisplayDesc& desc, const drm::PrimaryPlane& plane) {
  const std::string& path = card_.path;
  if (desc.mode.kind == display::ModeRequest::Kind::current) {
    if (!saved_.mode_valid)
      return make_error(ErrorCode::unsupported, path + ": mode current, but CRTC " + std::to_string(output_.crtc.id) +
                                                    " has no mode now: use preferred or WxH");
    output_.mode = saved_.mode;
  } else {
    drm::log_line(log_, path + " " + card_.connector.name + " lists " + drm::describe_modes(card_.connector.modes));
    Result<std::size_t> chosen = drm::choose_mode(card_.connector.modes, desc.mode);
    if (!chosen) return make_error(chosen.code(), path + " " + card_.connector.name + ": " + chosen.error().message);
    output_.mode = card_.connector.modes[*chosen];
  }
  Result<PixelFormat> format = choose_scanout_format(desc.format, plane);
  if (!format) return format.error();
  drm::log_line(log_, path + " " + card_.connector.name + ": mode " + drm::describe_mode(output_.mode) +
                          ", scanning out " + pixel_format_name(*format) + " through GBM");
  fill_info(desc, *format);
  return {};
}

// Among the plane's formats, one that GBM renders: the one asked for, else
// XRGB8888, else RGB565.
Result<PixelFormat> GbmDisplay::choose_scanout_format(PixelFormat wanted, const drm::PrimaryPlane& plane) const {
  const std::string& path = card_.path;
  if (wanted != PixelFormat::undefined && !renderable(wanted))
    return make_error(ErrorCode::unsupported, path + ": format " + drm::format_code_name(std::uint32_t(wanted)) +
                                                  ": GBM here renders XRGB8888 or RGB565");
  const auto& offered = plane.formats;
  if (wanted == PixelFormat::undefined)
    wanted = std::find(offered.begin(), offered.end(), std::uint32_t(PixelFormat::xrgb8888)) != offered.end()
                 ? PixelFormat::xrgb8888
                 : PixelFormat::rgb565;
  Result<PixelFormat> format = drm::choose_format(offered, wanted);
  if (!format) return make_error(format.code(), path + ": " + format.error().message);
  return *format;
}

void GbmDisplay::fill_info(const display::DisplayDesc& desc, PixelFormat format) {
  info_.format = format;
  info_.rotation = desc.rotation;
  info_.present = display::PresentMode::vsync;
  info_.mode_width = output_.mode.hdisplay;
  info_.mode_height = output_.mode.vdisplay;
  info_.width = turned(desc.rotation) ? info_.mode_height : info_.mode_width;
  info_.height = turned(desc.rotation) ? info_.mode_width : info_.mode_height;
  // The mode's exact rate: pixel clock (kHz) over the pixels of a frame.
  const std::uint64_t pixels = std::uint64_t{output_.mode.htotal} * output_.mode.vtotal;
  info_.refresh_mhz = pixels == 0 ? 0 : std::uint32_t(std::uint64_t{output_.mode.clock} * 1000000u / pixels);
  info_.buffer_count = 2;
  info_.bytes_per_buffer =
      std::size_t(info_.mode_width) * std::size_t(info_.mode_height) * std::size_t(bytes_per_pixel(info_.format));
}

Status GbmDisplay::create_surface() {
  const std::string& path = card_.path;
  device_ = gbm_create_device(fd());
  if (!device_) return make_error(ErrorCode::device_unavailable, path + ": gbm_create_device: " + std::strerror(errno));
  const auto format = std::uint32_t(info_.format);  // facet's formats are DRM fourcc codes, as GBM's
  surface_ = gbm_surface_create(device_, std::uint32_t(info_.mode_width), std::uint32_t(info_.mode_height), format,
                                GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING);
  if (!surface_)
    return make_error(ErrorCode::device_unavailable, path + ": gbm_surface_create " + std::to_string(info_.mode_width) +
                                                         "x" + std::to_string(info_.mode_height) + " " +
                                                         pixel_format_name(info_.format) + ": " + std::strerror(errno));
  Result<std::unique_ptr<GbmEgl>> egl = GbmEgl::create(device_, surface_, format, path);
  if (!egl) return egl.error();
  egl_ = std::move(*egl);
  drm::log_line(log_, path + ": EGL on GBM (" + gbm_device_get_backend_name(device_) + "), " +
                          std::to_string(info_.mode_width) + "x" + std::to_string(info_.mode_height) + " surface");
  return {};
}

Status GbmDisplay::connector_present() {
  Result<bool> connected = drm::connector_connected(fd(), output_.connector_id);
  if (!connected) return make_error(connected.code(), card_.path + ": " + connected.error().message);
  if (!*connected)
    return make_error(ErrorCode::device_lost,
                      card_.path + ": connector " + info_.connector + " is disconnected: the display is lost");
  return {};
}

Status GbmDisplay::lost_or(Error error) {
  if (Status connected = connector_present(); connected.code() == ErrorCode::device_lost) return connected;
  return error;
}

Result<display::Target> GbmDisplay::acquire() {
  FACET_CHECK(!acquired_, "GbmDisplay::acquire twice without a present");
  if (Status connected = connector_present(); !connected) return connected.error();
  if (pending_)
    if (Status waited = wait_for_flip(); !waited) return waited.error();
  acquired_ = true;
  acquired_ns_ = monotonic_ns();
  display::Target target;
  target.kind = display::TargetKind::egl;
  target.egl = display::EglTarget{egl_->display(), egl_->surface(), egl_->context(), info_.width, info_.height};
  target.frame = next_frame_;
  target.buffer = int(next_frame_ % 2);
  return target;
}

Status GbmDisplay::present(const display::PresentDesc& /*desc*/) {
  FACET_CHECK(acquired_, "GbmDisplay::present without an acquire");
  acquired_ = false;
  if (Status swapped = egl_->swap(); !swapped) return swapped;
  gbm_bo* bo = gbm_surface_lock_front_buffer(surface_);
  if (!bo) return make_error(ErrorCode::device_unavailable, card_.path + ": gbm_surface_lock_front_buffer failed");
  if (Status flipped = flip_to(bo); !flipped) {
    gbm_surface_release_buffer(surface_, bo);
    return flipped;
  }
  pending_frame_ = next_frame_++;
  ++timing_.presented;
  return {};
}

// The first frame sets the mode with its framebuffer; every frame, that one
// too, is then shown by a page flip with its event (drm_mode.h).
Status GbmDisplay::flip_to(gbm_bo* bo) {
  Result<std::uint32_t> framebuffer = framebuffer_of(fd(), bo, output_.framebuffers);
  if (!framebuffer) return make_error(framebuffer.code(), card_.path + ": " + framebuffer.error().message);
  if (!mode_set_) {
    if (Status set = set_mode(*framebuffer); !set) return set;
    mode_set_ = true;
  }
  if (drmModePageFlip(fd(), output_.crtc.id, *framebuffer, DRM_MODE_PAGE_FLIP_EVENT, this) != 0)
    return lost_or(make_error(
        ErrorCode::device_unavailable,
        card_.path + ": drmModePageFlip on CRTC " + std::to_string(output_.crtc.id) + ": " + std::strerror(errno)));
  pending_ = bo;
  return {};
}

Status GbmDisplay::set_mode(std::uint32_t framebuffer) {
  std::uint32_t connector = output_.connector_id;
  drmModeModeInfo mode = output_.mode;
  if (drmModeSetCrtc(fd(), output_.crtc.id, framebuffer, 0, 0, &connector, 1, &mode) != 0)
    return make_error(ErrorCode::device_unavailable, card_.path + ": drmModeSetCrtc " + drm::describe_mode(mode) +
                                                         " on CRTC " + std::to_string(output_.crtc.id) + ": " +
                                                         std::strerror(errno));
  return {};
}

void GbmDisplay::page_flip_handler(int /*fd*/, unsigned int sequence, unsigned int seconds, unsigned int microseconds,
                                   void* user) {
  static_cast<GbmDisplay*>(user)->on_flip(sequence, seconds, microseconds);
}

// The flipped-to buffer object is shown; the one it replaced goes back to the
// surface for a later frame to draw into.
void GbmDisplay::on_flip(unsigned int sequence, unsigned int seconds, unsigned int microseconds) {
  if (!pending_) return;
  const std::int64_t shown_ns = std::int64_t(seconds) * 1000000000 + std::int64_t{microseconds} * 1000;
  const std::int64_t earliest = std::max(acquired_ns_, timing_.last.time_ns);
  const std::int64_t period = info_.refresh_period_ns();
  if (period > 0 && shown_ns > earliest) timing_.missed += std::uint64_t((shown_ns - earliest) / period);
  ++timing_.flips;
  timing_.last = display::Flip{pending_frame_, sequence, shown_ns};
  if (front_) {
    gbm_surface_release_buffer(surface_, front_);
    ++output_.buffers_released;
  }
  front_ = std::exchange(pending_, nullptr);
}

Status GbmDisplay::dispatch_events() {
  drmEventContext context{};
  context.version = 2;
  context.page_flip_handler = page_flip_handler;
  pollfd readable{fd(), POLLIN, 0};
  while (::poll(&readable, 1, 0) == 1)
    if (drmHandleEvent(fd(), &context) != 0)
      return lost_or(
          make_error(ErrorCode::device_unavailable, card_.path + ": drmHandleEvent: " + std::strerror(errno)));
  return {};
}

Status GbmDisplay::wait_for_flip() {
  const std::int64_t deadline = monotonic_ns() / 1000000 + flip_timeout_ms_;
  while (pending_) {
    const std::int64_t left = deadline - monotonic_ns() / 1000000;
    pollfd readable{fd(), POLLIN, 0};
    const int ready = left > 0 ? ::poll(&readable, 1, int(left)) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0)
      return lost_or(make_error(ErrorCode::timed_out, card_.path + ": no page-flip event from CRTC " +
                                                          std::to_string(output_.crtc.id) + " within " +
                                                          std::to_string(flip_timeout_ms_) + " ms"));
    if (Status events = dispatch_events(); !events) return events;
  }
  return {};
}

display::FlipTiming GbmDisplay::timing() const {
  display::FlipTiming timing = timing_;
  timing.pending = pending_ ? 1 : 0;
  return timing;
}

void GbmDisplay::restore_crtc() {
  std::uint32_t connector = output_.connector_id;
  const bool put_back = saved_.mode_valid && saved_.framebuffer != 0;
  const int result = put_back ? drmModeSetCrtc(fd(), output_.crtc.id, saved_.framebuffer, saved_.x, saved_.y,
                                               &connector, 1, &saved_.mode)
                              : drmModeSetCrtc(fd(), output_.crtc.id, 0, 0, 0, nullptr, 0, nullptr);
  if (result != 0)
    drm::log_line(log_, card_.path + ": putting CRTC " + std::to_string(output_.crtc.id) +
                            " back as it was found failed: " + std::strerror(errno));
}

// The CRTC is put back before the buffer objects go: their framebuffers are
// removed with them (gbm_framebuffers.h) and must not be scanned out then.
GbmDisplay::~GbmDisplay() {
  if (pending_)
    if (Status waited = wait_for_flip(); !waited) drm::log_line(log_, waited.message());
  if (mode_set_) restore_crtc();
  if (surface_) {
    if (pending_) gbm_surface_release_buffer(surface_, pending_);
    if (front_) gbm_surface_release_buffer(surface_, front_);
  }
  egl_.reset();
  if (surface_) gbm_surface_destroy(surface_);
  if (device_) gbm_device_destroy(device_);
}

}  // namespace facet::gbm
