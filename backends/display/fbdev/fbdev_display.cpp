// The fbdev display (fbdev_display.h): open, buffers, present by pan.
#include "backends/display/fbdev/fbdev_display.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "backends/display/fbdev/fb_format.h"
#include "runtime/core/check.h"

namespace facet::fbdev {
namespace {

constexpr std::uint32_t max_side = 16384;
constexpr std::int64_t default_refresh_ns = 16'666'667;  // 60 Hz, where the timings say nothing

Error device_error(ErrorCode code, const std::string& device, const std::string& what, int error) {
  return make_error(code, "fbdev: " + fb_error_text(device, what, error));
}

Error device_problem(ErrorCode code, const std::string& device, const std::string& what) {
  return make_error(code, "fbdev: " + device + ": " + what);
}

// The refresh from the screen info's timings (pixclock in picoseconds a
// pixel, margins and sync lengths in pixels and lines), in millihertz; 0 when
// the driver gives no pixel clock (many, DRM's fbdev emulation among them).
std::uint32_t refresh_mhz_of(const fb_var_screeninfo& v) {
  if (v.pixclock == 0) return 0;
  const double columns = double(v.left_margin) + v.xres + v.right_margin + v.hsync_len;
  const double lines = double(v.upper_margin) + v.yres + v.lower_margin + v.vsync_len;
  const double mhz = 1e15 / (double(v.pixclock) * columns * lines);
  return mhz >= 1000.0 && mhz <= 1'000'000.0 ? std::uint32_t(mhz + 0.5) : 0;
}

bool unsupported_errno(int error) {
  return error == ENOTTY || error == EINVAL || error == ENOSYS || error == EOPNOTSUPP;
}

}  // namespace

void log_line(const FbdevLog& log, const std::string& line) {
  if (log.write) {
    log.write(log.user, line);
    return;
  }
  std::fprintf(stderr, "facet fbdev: %s\n", line.c_str());
}

FbdevDisplay::FbdevDisplay(const FbdevDisplayDesc& desc, std::unique_ptr<FbDevice> device)
    : desc_(desc.display), log_(desc.log), device_(std::move(device)), clock_(desc.clock) {
  if (!clock_) {
    own_clock_ = std::make_unique<loop::SteadyClock>();
    clock_ = own_clock_.get();
  }
  vsync_ = std::make_unique<VsyncWaiter>(*device_, *clock_, desc_.flip_timeout_ms, desc.vsync_failures_allowed, log_);
}

Result<std::unique_ptr<FbdevDisplay>> FbdevDisplay::open(FbdevDisplayDesc desc) {
  if (Status valid = display::validate_display_desc(desc.display); !valid) return valid.error();
  std::unique_ptr<FbDevice> device = std::move(desc.device);
  if (!device) {
    Result<std::unique_ptr<FbDevice>> opened =
        open_fb_device(desc.display.device.empty() ? "/dev/fb0" : desc.display.device);
    if (!opened) return opened.error();
    device = std::move(*opened);
  }
  std::unique_ptr<FbdevDisplay> display(new FbdevDisplay(desc, std::move(device)));
  if (Status read = display->read_screen_info(); !read) return read.error();
  display->found_ = display->variable_;
  if (Status fits = display->check_request(); !fits) return fits.error();
  display->choose_buffers(desc.display.buffers);
  if (Status mapped = display->map_screen(); !mapped) return mapped.error();
  display->describe();
  return display;
}

Status FbdevDisplay::read_screen_info() {
  const std::string& path = device_->path();
  if (int error = device_->get_fixed(fixed_); error != 0)
    return device_error(ErrorCode::device_unavailable, path, "FBIOGET_FSCREENINFO (not a framebuffer?)", error);
  if (int error = device_->get_variable(variable_); error != 0)
    return device_error(ErrorCode::device_unavailable, path, "FBIOGET_VSCREENINFO", error);
  output_.id = std::string(fixed_.id, strnlen(fixed_.id, sizeof fixed_.id));
  // drm_fb_helper names its framebuffers "%sdrmfb" with the DRM driver's name,
  // and pans by a blocking atomic commit (drm_fb_helper_pan_display), which
  // returns after the vblank that shows the new rows.
  output_.pan_shows = output_.id.size() > 5 && output_.id.ends_with("drmfb");
  output_.virtual_height = variable_.yres_virtual;
  output_.line_length = fixed_.line_length;
  return {};
}

// The geometry the kernel reported, checked before any of it is used as a
// size, then the request against it.
Status FbdevDisplay::check_request() {
  const std::string& path = device_->path();
  Result<PixelFormat> format = pixel_format_of(path, fixed_, variable_);
  if (!format) return format.error();
  format_ = *format;
  const std::uint32_t width = variable_.xres, height = variable_.yres;
  if (width < 1 || width > max_side || height < 1 || height > max_side)
    return device_problem(ErrorCode::bad_format, path,
                          "screen " + std::to_string(width) + "x" + std::to_string(height) + " is not 1..16384 a side");
  const std::uint64_t row_bytes = std::uint64_t(width) * std::uint64_t(bytes_per_pixel(format_));
  if (fixed_.line_length < row_bytes || std::uint64_t(fixed_.line_length) * height > fixed_.smem_len)
    return device_problem(ErrorCode::bad_format, path,
                          "line length " + std::to_string(fixed_.line_length) + " and " + std::to_string(height) +
                              " rows do not fit rows of " + std::to_string(row_bytes) + " bytes in the " +
                              std::to_string(fixed_.smem_len) + " bytes of screen memory");
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (desc_.format != PixelFormat::undefined && desc_.format != format_)
    return device_problem(ErrorCode::unsupported, path,
                          std::string("format ") + pixel_format_name(desc_.format) + " asked, but the framebuffer is " +
                              pixel_format_name(format_) + " (" + bitfields_text(variable_) + ")");
  if (desc_.mode.kind == display::ModeRequest::Kind::size &&
      (std::uint32_t(desc_.mode.width) != width || std::uint32_t(desc_.mode.height) != height))
    return device_problem(ErrorCode::unsupported, path,
                          "mode " + display::mode_request_text(desc_.mode) + " asked, but the framebuffer is " + size +
                              " (fbdev drives the size it is set to: mode current)");
  return {};
}

// Screens of the mode's height that both the virtual height and the screen
// memory hold, where the driver pans at all (ypanstep 0: it cannot) and a
// screen's height is a multiple of its pan step.
std::int32_t FbdevDisplay::buffers_that_fit() const {
  if (fixed_.ypanstep == 0 || variable_.yres % fixed_.ypanstep != 0) return 1;
  const std::uint64_t screen_bytes = std::uint64_t(fixed_.line_length) * variable_.yres;
  const std::uint64_t in_virtual = variable_.yres_virtual / variable_.yres;
  const std::uint64_t in_memory = fixed_.smem_len / screen_bytes;
  return std::int32_t(std::min<std::uint64_t>({in_virtual, in_memory, 2}));
}

// FBIOPUT_VSCREENINFO with the virtual height of `wanted` screens; the kernel
// answers with what it made (DRM's fbdev emulation refuses a virtual size
// beyond the buffer it allocated: drm_fbdev_overalloc sets that).
bool FbdevDisplay::grow_virtual_height(std::int32_t wanted) {
  fb_var_screeninfo grown = variable_;
  grown.yres_virtual = variable_.yres * std::uint32_t(wanted);
  grown.xoffset = 0;
  grown.yoffset = 0;
  grown.activate = FB_ACTIVATE_NOW;
  const int error = device_->put_variable(grown);
  if (error != 0) {
    log_line(log_,
             fb_error_text(device_->path(),
                           "FBIOPUT_VSCREENINFO to a virtual height of " + std::to_string(grown.yres_virtual), error));
    return false;
  }
  if (!read_screen_info().ok()) return false;
  output_.grew_virtual = true;
  return true;
}

// Two screens at most: every frame waits for the refresh of the one before
// (fbdev says nothing of when a pan was shown but through FBIO_WAITFORVSYNC),
// so a third would never be drawn while two are busy.
void FbdevDisplay::choose_buffers(std::int32_t wanted) {
  wanted = std::min(wanted, 2);
  if (buffers_that_fit() < wanted && fixed_.ypanstep != 0) grow_virtual_height(wanted);
  buffer_count_ = std::min(buffers_that_fit(), wanted);
  if (buffer_count_ < 2) {
    buffer_count_ = 1;
    log_line(log_, device_->path() + ": virtual height " + std::to_string(variable_.yres_virtual) + " for " +
                       std::to_string(variable_.yres) + " rows, ypanstep " + std::to_string(fixed_.ypanstep) +
                       ": one buffer, no pan (frames may tear)");
  }
  output_.panning = buffer_count_ > 1;
}

Status FbdevDisplay::map_screen() {
  // The kernel maps from smem_start's page: the screen begins that far in.
  const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE));
  const std::size_t offset = std::size_t(fixed_.smem_start % page);
  int error = 0;
  std::uint8_t* mapped = device_->map(offset + fixed_.smem_len, error);
  if (!mapped) return device_error(ErrorCode::device_unavailable, device_->path(), "mmap of the screen memory", error);
  screen_ = mapped + offset;
  return {};
}

void FbdevDisplay::describe() {
  const bool turned = desc_.rotation == Rotation::cw90 || desc_.rotation == Rotation::cw270;
  const std::int32_t width = std::int32_t(variable_.xres), height = std::int32_t(variable_.yres);
  info_.driver = "fbdev";
  info_.device = device_->path();
  info_.width = turned ? height : width;
  info_.height = turned ? width : height;
  info_.mode_width = width;
  info_.mode_height = height;
  info_.format = format_;
  info_.rotation = desc_.rotation;
  info_.present = desc_.present;
  info_.target = display::TargetKind::cpu;
  info_.refresh_mhz = refresh_mhz_of(variable_);
  info_.buffer_count = buffer_count_;
  info_.bytes_per_buffer = std::size_t(fixed_.line_length) * std::size_t(height);
  shadow_stride_ = info_.width * bytes_per_pixel(format_);
  info_.shadow_bytes = std::size_t(shadow_stride_) * std::size_t(info_.height);
  shadow_.assign((info_.shadow_bytes + 3) / 4, 0);
  refresh_ns_ = info_.refresh_mhz ? info_.refresh_period_ns() : default_refresh_ns;
  front_ = std::int32_t(variable_.yoffset / variable_.yres);
  if (front_ >= buffer_count_) front_ = 0;
  log_line(log_, device_->path() + " (" + output_.id + "): " + std::to_string(width) + "x" + std::to_string(height) +
                     " " + pixel_format_name(format_) + " (" + bitfields_text(variable_) + "), line length " +
                     std::to_string(fixed_.line_length) + ", virtual height " + std::to_string(variable_.yres_virtual) +
                     ": " + std::to_string(buffer_count_) +
                     (output_.panning ? " buffers, FBIOPAN_DISPLAY" : " buffer"));
}

FbdevDisplay::~FbdevDisplay() { restore(); }

// The screen as it was found: unblanked, its virtual size and offset, so that
// the console (fbcon) that shares the framebuffer draws where it did.
void FbdevDisplay::restore() {
  if (!powered_) device_->blank(FB_BLANK_UNBLANK);
  if (output_.grew_virtual) {
    fb_var_screeninfo found = found_;
    found.activate = FB_ACTIVATE_NOW;
    if (int error = device_->put_variable(found); error != 0)
      log_line(log_, fb_error_text(device_->path(), "putting the screen info back (FBIOPUT_VSCREENINFO)", error));
  } else if (output_.panning && variable_.yoffset != found_.yoffset) {
    if (int error = device_->pan(found_); error != 0)
      log_line(log_, fb_error_text(device_->path(), "panning back to the rows found (FBIOPAN_DISPLAY)", error));
  }
}

RotatedOutput FbdevDisplay::output_of(std::int32_t buffer) const {
  std::uint8_t* pixels = screen_ + std::size_t(buffer) * info_.bytes_per_buffer;
  return {{pixels, std::int32_t(fixed_.line_length), info_.mode_width, info_.mode_height, format_},
          info_.rotation,
          info_.width,
          info_.height};
}

void FbdevDisplay::complete_flip() {
  flip_pending_ = false;
  ++timing_.flips;
  timing_.pending = 0;
  timing_.last = {pending_frame_, timing_.flips, clock_->now_ns()};
}

// The refresh that shows the frame presented last: FBIO_WAITFORVSYNC while
// it works, else the clock, one refresh after that frame's present.
void FbdevDisplay::wait_for_flip() {
  if (!vsync_->wait()) clock_->sleep_until(presented_ns_ + refresh_ns_);
  complete_flip();
}

Result<display::Target> FbdevDisplay::acquire() {
  FACET_CHECK(acquired_ < 0, "FbdevDisplay::acquire: the previous target was not presented");
  if (flip_pending_) wait_for_flip();
  acquired_ = buffer_count_ > 1 ? (front_ + 1) % buffer_count_ : 0;
  display::Target target;
  target.kind = display::TargetKind::cpu;
  target.frame = next_frame_;
  target.buffer = acquired_;
  target.cpu.output = output_of(acquired_);
  target.cpu.color = {shadow_.data(), shadow_stride_, info_.width, info_.height, format_};
  return target;
}

Status FbdevDisplay::pan_to(std::int32_t buffer) {
  fb_var_screeninfo panned = variable_;
  panned.xoffset = 0;
  panned.yoffset = std::uint32_t(buffer) * variable_.yres;
  if (int error = device_->pan(panned); error != 0)
    return device_error(error == ENODEV ? ErrorCode::device_lost : ErrorCode::device_unavailable, device_->path(),
                        "FBIOPAN_DISPLAY to row " + std::to_string(panned.yoffset), error);
  variable_.yoffset = panned.yoffset;
  front_ = buffer;
  return {};
}

Status FbdevDisplay::present(const display::PresentDesc& desc) {
  FACET_CHECK(acquired_ >= 0, "FbdevDisplay::present: no target was acquired");
  const std::int32_t buffer = std::exchange(acquired_, -1);
  const auto* shadow = reinterpret_cast<const std::uint8_t*>(shadow_.data());
  if (desc.written == display::CpuWritten::color)
    copy_rotated(output_of(buffer), shadow, shadow_stride_, {0, 0, info_.width, info_.height});
  if (buffer_count_ > 1)
    if (Status panned = pan_to(buffer); !panned) return panned;
  pending_frame_ = next_frame_++;
  ++timing_.presented;
  presented_ns_ = clock_->now_ns();
  flip_pending_ = true;
  timing_.pending = 1;
  // immediate: shown as soon as the pan (or the copy) is done; it may tear.
  // A pan that returned after its refresh is shown already.
  if (desc_.present == display::PresentMode::immediate || (output_.panning && output_.pan_shows)) complete_flip();
  return {};
}

Status FbdevDisplay::set_power(bool on) {
  const int error = device_->blank(on ? FB_BLANK_UNBLANK : FB_BLANK_POWERDOWN);
  if (error != 0)
    return device_error(unsupported_errno(error) ? ErrorCode::unsupported : ErrorCode::device_unavailable,
                        device_->path(), on ? "FBIOBLANK unblank" : "FBIOBLANK powerdown", error);
  powered_ = on;
  return {};
}

}  // namespace facet::fbdev
