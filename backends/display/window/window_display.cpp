#include "backends/display/window/window_display.h"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <utility>

#include "runtime/core/check.h"

namespace facet::window {
namespace {

constexpr std::int32_t max_side = 16384;
constexpr std::int32_t max_scale = 8;

std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return std::int64_t(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

Error bad_field(const std::string& what) { return make_error(ErrorCode::invalid_argument, "window display: " + what); }

bool turned(Rotation rotation) { return rotation == Rotation::cw90 || rotation == Rotation::cw270; }

// The logical size: the mode's (turned for a portrait panel) where the desc
// names one, else width x height (preferred and current, which a board's
// configuration may say, mean no size of their own on a desktop).
void logical_size(const WindowDisplayDesc& desc, std::int32_t& width, std::int32_t& height) {
  width = desc.width;
  height = desc.height;
  if (desc.display.mode.kind != display::ModeRequest::Kind::size) return;
  const bool swap = turned(desc.display.rotation);
  width = swap ? desc.display.mode.height : desc.display.mode.width;
  height = swap ? desc.display.mode.width : desc.display.mode.height;
}

Status validate(const WindowDisplayDesc& desc) {
  std::int32_t width = 0, height = 0;
  logical_size(desc, width, height);
  if (width < 1 || width > max_side || height < 1 || height > max_side)
    return bad_field("size " + std::to_string(width) + "x" + std::to_string(height) + ": each side must be 1..16384");
  if (desc.scale < 1 || desc.scale > max_scale)
    return bad_field("scale " + std::to_string(desc.scale) + ": expected 1..8");
  if (std::int64_t(width) * desc.scale > max_side || std::int64_t(height) * desc.scale > max_side)
    return bad_field("size x scale is more than 16384 window pixels a side");
  if (desc.renderer == WindowRenderer::gles2 && (desc.scale != 1 || desc.display.rotation != Rotation::none))
    return bad_field("renderer gles2: scale " + std::to_string(desc.scale) + ", rotation " +
                     std::to_string(rotation_degrees(desc.display.rotation)) +
                     ": the GLES2 backend draws the window's surface itself, at scale 1 and unturned");
  const PixelFormat format =
      desc.display.format == PixelFormat::undefined ? PixelFormat::xrgb8888 : desc.display.format;
  if (!pixel_format_name(format)) return bad_field("format: not a pixel format facet knows");
  if (!sdl_format_for(format))
    return make_error(ErrorCode::unsupported, std::string("window display: format ") + pixel_format_name(format) +
                                                  ": SDL has no texture of that byte order (XRGB8888, ARGB8888, "
                                                  "ABGR8888, RGB565, BGR565)");
  return {};
}

display::DisplayInfo info_for(const WindowDisplayDesc& desc) {
  display::DisplayInfo info;
  info.driver = "window";
  info.device = "SDL2";
  logical_size(desc, info.width, info.height);
  const bool swap = turned(desc.display.rotation);
  info.mode_width = swap ? info.height : info.width;
  info.mode_height = swap ? info.width : info.height;
  info.format = desc.display.format == PixelFormat::undefined ? PixelFormat::xrgb8888 : desc.display.format;
  info.rotation = desc.display.rotation;
  info.present = desc.display.present;
  const std::size_t frame_bytes =
      std::size_t(info.width) * std::size_t(info.height) * std::size_t(bytes_per_pixel(info.format));
  info.bytes_per_buffer = frame_bytes;
  if (desc.renderer == WindowRenderer::gles2) {
    info.target = display::TargetKind::egl;
    info.buffer_count = 2;  // an EGL window surface's front and back buffers
    return info;
  }
  info.target = display::TargetKind::cpu;
  info.buffer_count = 1;  // the streaming texture; the renderer's own buffers are SDL's
  info.shadow_bytes = frame_bytes;
  return info;
}

WindowInputDesc input_desc(const WindowDisplayDesc& desc, const display::DisplayInfo& info, std::uint32_t window_id) {
  WindowInputDesc input;
  input.geometry = {info.rotation, info.width, info.height, desc.scale};
  input.queue = desc.input;
  input.actions = desc.actions;
  input.window_id = window_id;
  return input;
}

}  // namespace

Result<std::unique_ptr<WindowDisplay>> WindowDisplay::create(const WindowDisplayDesc& desc) {
  if (Status valid = validate(desc); !valid) return valid.error();
  if (Status shared = display::validate_display_desc(desc.display); !shared) return shared.error();
  std::unique_ptr<WindowDisplay> display(new WindowDisplay(desc, info_for(desc)));
  Result<std::unique_ptr<SdlVideo>> video = SdlVideo::start();
  if (!video) return video.error();
  display->video_ = std::move(*video);
  if (Status opened = display->open_window(desc); !opened) return opened.error();
  return display;
}

WindowDisplay::WindowDisplay(const WindowDisplayDesc& desc, display::DisplayInfo info)
    : info_(std::move(info)),
      input_(input_desc(desc, info_, 0)),
      scale_(desc.scale),
      close_raises_sigterm_(desc.close_raises_sigterm) {
  shadow_stride_ = info_.width * bytes_per_pixel(info_.format);
  shadow_.assign((info_.shadow_bytes + 3) / 4, 0);
}

WindowDisplay::~WindowDisplay() {
  if (locked_) SDL_UnlockTexture(texture_.get());
  // The texture, renderer and window go before SDL's video subsystem.
  texture_.reset();
  renderer_.reset();
  gles_.reset();
  window_.reset();
}

Status WindowDisplay::open_window(const WindowDisplayDesc& desc) {
  const bool gles2 = desc.renderer == WindowRenderer::gles2;
  if (gles2) {
    SDL_SetHint(SDL_HINT_VIDEO_X11_FORCE_EGL, "1");
    SdlGlesContext::request_attributes();
  }
  window_.reset(SDL_CreateWindow(desc.title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED,
                                 info_.mode_width * scale_, info_.mode_height * scale_,
                                 SDL_WINDOW_SHOWN | (gles2 ? SDL_WINDOW_OPENGL : 0)));
  if (!window_) return sdl_error(ErrorCode::device_unavailable, "SDL_CreateWindow");
  Result<int> fd = x11_connection_fd(window_.get());
  if (!fd) return fd.error();
  x11_fd_ = *fd;
  const char* display_name = std::getenv("DISPLAY");
  info_.device =
      std::string("SDL2 ") + SDL_GetCurrentVideoDriver() + (display_name ? std::string(" ") + display_name : "");
  if (gles2) {
    Result<std::unique_ptr<SdlGlesContext>> gles = SdlGlesContext::create(window_.get(), desc.display.present);
    if (!gles) return gles.error();
    gles_ = std::move(*gles);
  } else {
    if (Status made = open_renderer(desc.renderer, desc.display.present); !made) return made;
    if (Status made = open_texture(); !made) return made;
  }
  SDL_DisplayMode mode;
  if (SDL_GetWindowDisplayMode(window_.get(), &mode) == 0 && mode.refresh_rate > 0)
    info_.refresh_mhz = std::uint32_t(mode.refresh_rate) * 1000;
  input_ = WindowInput(input_desc(desc, info_, SDL_GetWindowID(window_.get())));
  return {};
}

Status WindowDisplay::open_texture() {
  texture_.reset(SDL_CreateTexture(renderer_.get(), *sdl_format_for(info_.format), SDL_TEXTUREACCESS_STREAMING,
                                   info_.mode_width, info_.mode_height));
  if (!texture_) return sdl_error(ErrorCode::device_unavailable, "SDL_CreateTexture");
  // The texture's pixels replace the window's: no blending with what was there.
  SDL_SetTextureBlendMode(texture_.get(), SDL_BLENDMODE_NONE);
  SDL_SetTextureScaleMode(texture_.get(), SDL_ScaleModeNearest);
  return {};
}

Status WindowDisplay::open_renderer(WindowRenderer renderer, display::PresentMode present) {
  const std::uint32_t vsync = present == display::PresentMode::vsync ? SDL_RENDERER_PRESENTVSYNC : 0;
  if (renderer == WindowRenderer::automatic) {
    renderer_.reset(SDL_CreateRenderer(window_.get(), -1, vsync));
    if (renderer_) return {};
  }
  // The window's surface as X's own image (XShmPutImage), not a texture of
  // an OpenGL context SDL would start for it (which costs a GL start-up and
  // is what the software renderer is asked not to need).
  SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
  renderer_.reset(SDL_CreateRenderer(window_.get(), -1, SDL_RENDERER_SOFTWARE | vsync));
  if (!renderer_) return sdl_error(ErrorCode::device_unavailable, "SDL_CreateRenderer(SDL_RENDERER_SOFTWARE)");
  return {};
}

Result<display::Target> WindowDisplay::acquire_egl() {
  FACET_CHECK(!egl_acquired_, "WindowDisplay::acquire: the previous target was not presented");
  Result<display::EglTarget> egl = gles_->make_current(info_.width, info_.height);
  if (!egl) return egl.error();
  egl_acquired_ = true;
  display::Target target;
  target.kind = display::TargetKind::egl;
  target.egl = *egl;
  target.frame = next_frame_;
  return target;
}

Result<display::Target> WindowDisplay::acquire() {
  if (gles_) return acquire_egl();
  FACET_CHECK(!locked_, "WindowDisplay::acquire: the previous target was not presented");
  if (SDL_LockTexture(texture_.get(), nullptr, &locked_, &locked_pitch_) != 0) {
    locked_ = nullptr;
    return sdl_error(ErrorCode::device_lost, "SDL_LockTexture");
  }
  display::Target target;
  target.kind = display::TargetKind::cpu;
  target.frame = next_frame_;
  target.buffer = 0;
  const ColorSurface scan_out{locked_, locked_pitch_, info_.mode_width, info_.mode_height, info_.format};
  target.cpu.output = {scan_out, info_.rotation, info_.width, info_.height};
  target.cpu.color = {shadow_.data(), shadow_stride_, info_.width, info_.height, info_.format};
  return target;
}

Status WindowDisplay::present_egl() {
  FACET_CHECK(egl_acquired_, "WindowDisplay::present: no target was acquired");
  egl_acquired_ = false;
  gles_->swap();
  return count_flip();
}

Status WindowDisplay::present(const display::PresentDesc& desc) {
  if (gles_) return present_egl();
  FACET_CHECK(locked_ != nullptr, "WindowDisplay::present: no target was acquired");
  if (desc.written == display::CpuWritten::color) {
    const ColorSurface scan_out{locked_, locked_pitch_, info_.mode_width, info_.mode_height, info_.format};
    copy_rotated({scan_out, info_.rotation, info_.width, info_.height},
                 reinterpret_cast<const std::uint8_t*>(shadow_.data()), shadow_stride_,
                 {0, 0, info_.width, info_.height});
  }
  SDL_UnlockTexture(texture_.get());
  locked_ = nullptr;
  if (Status drawn = draw_texture(); !drawn) return drawn;
  return count_flip();
}

// A frame is shown once present() has handed it to SDL: its flip, then
// the events that came meanwhile.
Status WindowDisplay::count_flip() {
  const std::uint64_t frame = next_frame_++;
  ++timing_.presented;
  ++timing_.flips;
  timing_.last = {frame, timing_.flips, monotonic_ns()};
  // Presenting talks to the X server, and Xlib keeps what came meanwhile in
  // its own queue, where poll() on the fd cannot see it: read it now, so the
  // loop's sleep that follows wakes for the next event.
  return dispatch_events();
}

Status WindowDisplay::draw_texture() {
  SDL_Renderer* renderer = renderer_.get();
  if (SDL_SetRenderDrawColor(renderer, 0, 0, 0, 255) != 0 || SDL_RenderClear(renderer) != 0)
    return sdl_error(ErrorCode::device_lost, "SDL_RenderClear");
  const SDL_Rect shown{0, 0, info_.mode_width * scale_, info_.mode_height * scale_};
  if (powered_ && SDL_RenderCopy(renderer, texture_.get(), nullptr, &shown) != 0)
    return sdl_error(ErrorCode::device_lost, "SDL_RenderCopy");
  SDL_RenderPresent(renderer);
  return {};
}

Status WindowDisplay::dispatch_events() {
  SDL_PumpEvents();
  SDL_Event event;
  const std::int64_t now = monotonic_ns();
  while (SDL_PollEvent(&event) == 1)
    if (input_.handle(event, now) == WindowEventResult::close) on_close();
  return {};
}

void WindowDisplay::on_close() {
  if (close_requested_) return;  // one SIGTERM for a close, however often it is clicked
  close_requested_ = true;
  if (close_raises_sigterm_) std::raise(SIGTERM);
}

Status WindowDisplay::set_power(bool on) {
  if (gles_) return display::Display::set_power(on);  // the backend draws the surface: black is its to draw
  powered_ = on;
  return {};
}

}  // namespace facet::window
