#include "apps/common/display_option.h"

#include <poll.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

#include "backends/display/headless/headless_display.h"
#include "runtime/config/config_apply.h"
#include "runtime/config/config_enum_names.h"
#include "runtime/config/config_sources.h"
#include "runtime/config/spec_fields.h"

#if FACET_HAVE_DRM
#include "backends/display/drm/drm_display.h"
#endif
#if FACET_HAVE_WINDOW
#include "backends/display/window/window_display.h"
#endif
#if FACET_HAVE_FBDEV
#include "backends/display/fbdev/fbdev_display.h"
#endif

namespace facet::apps {
namespace {

Error bad_key(std::string_view key, std::string_view value, const char* expected) {
  return make_error(ErrorCode::invalid_argument,
                    "--display: " + std::string(key) + "=" + std::string(value) + ": expected " + expected);
}

// "60", "59.94": hertz with up to three decimals, 1..1000, in millihertz.
std::optional<std::uint32_t> parse_refresh_mhz(std::string_view text) {
  const std::size_t dot = text.find('.');
  const std::string_view whole = text.substr(0, dot);
  const std::string_view fraction = dot == std::string_view::npos ? std::string_view{} : text.substr(dot + 1);
  if (whole.empty() || fraction.size() > 3 || (dot != std::string_view::npos && fraction.empty())) return std::nullopt;
  std::uint32_t hz = 0, thousandths = 0;
  if (std::from_chars(whole.data(), whole.data() + whole.size(), hz).ptr != whole.data() + whole.size())
    return std::nullopt;
  for (std::size_t i = 0; i < 3; ++i) {
    const char digit = i < fraction.size() ? fraction[i] : '0';
    if (digit < '0' || digit > '9') return std::nullopt;
    thousandths = thousandths * 10 + std::uint32_t(digit - '0');
  }
  if (hz > 1000) return std::nullopt;
  const std::uint32_t mhz = hz * 1000 + thousandths;
  if (mhz < 1000 || mhz > 1000000) return std::nullopt;
  return mhz;
}

// A headless key taken into `headless`; false for a key that is not one.
Result<bool> take_headless_key(const config::SpecField& field, HeadlessOptions& headless) {
  if (field.name == "png") {
    if (field.value.empty()) return bad_key(field.name, field.value, "a file pattern such as out/frame_%04d.png");
    headless.png_pattern = field.value;
    return true;
  }
  if (field.name == "refresh") {
    const std::optional<std::uint32_t> mhz = parse_refresh_mhz(field.value);
    if (!mhz) return bad_key(field.name, field.value, "a rate in hertz, 1..1000 (60, 59.94)");
    headless.refresh_mhz = *mhz;
    return true;
  }
  if (field.name == "size") {
    const Result<display::ModeRequest> size = display::parse_mode_request(field.value);
    if (!size || size->kind != display::ModeRequest::Kind::size || size->refresh_hz != 0)
      return bad_key(field.name, field.value, "WxH, each side 1..16384");
    headless.width = size->width;
    headless.height = size->height;
    return true;
  }
  return false;
}

// A DRM key taken into `drm`; false for a key that is not one.
Result<bool> take_drm_key(const config::SpecField& field, DrmOptions& drm) {
  if (field.name != "atomic") return false;
  if (field.value == "auto") drm.atomic = DrmAtomic::automatic;
  else if (field.value == "on") drm.atomic = DrmAtomic::on;
  else if (field.value == "off") drm.atomic = DrmAtomic::off;
  else return bad_key(field.name, field.value, "auto, on or off");
  return true;
}

// A window key taken into `window`; false for a key that is not one.
Result<bool> take_window_key(const config::SpecField& field, WindowOptions& window) {
  if (field.name == "renderer") {
    if (field.value != "auto" && field.value != "software") return bad_key(field.name, field.value, "auto or software");
    window.software = field.value == "software";
    return true;
  }
  if (field.name == "hold") {
    if (field.value != "on" && field.value != "off") return bad_key(field.name, field.value, "on or off");
    window.hold = field.value == "on";
    return true;
  }
  if (field.name != "scale") return false;
  std::int32_t scale = 0;
  const char* end = field.value.data() + field.value.size();
  const auto [last, error] = std::from_chars(field.value.data(), end, scale);
  if (error != std::errc{} || last != end || scale < 1 || scale > 8)
    return bad_key(field.name, field.value, "an integer scale, 1..8");
  window.scale = scale;
  return true;
}

// A key that is neither the headless driver's nor the display section's:
// refused here, so that the suggestion can be a headless key too (pgn: png).
Status check_known_key(const config::SpecField& field) {
  std::vector<std::string_view> names = config::short_names_in("display");
  for (std::string_view name : names)
    if (field.name == name) return {};
  names.insert(names.end(), {"png", "refresh", "size", "atomic", "scale", "renderer", "hold"});
  std::string keys;
  for (std::string_view name : names) keys += (keys.empty() ? "" : ", ") + std::string(name);
  return make_error(ErrorCode::invalid_argument, "--display: unknown key \"" + field.name + "\"" +
                                                     config::did_you_mean(field.name, names) + " (keys: " + keys + ")");
}

// A value quoted for split_spec: inside double quotes, '"' and '\' escaped.
std::string spec_quoted(std::string_view value) {
  std::string text = "\"";
  for (char c : value) {
    if (c == '"' || c == '\\') text += '\\';
    text += c;
  }
  return text + "\"";
}

display::ModeRequest mode_request_from(const config::DisplayMode& mode) {
  switch (mode.kind) {
    case config::DisplayMode::Kind::preferred: return {};
    case config::DisplayMode::Kind::current: return {display::ModeRequest::Kind::current};
    case config::DisplayMode::Kind::size: break;
  }
  return {display::ModeRequest::Kind::size, mode.width, mode.height, mode.refresh_hz};
}

display::PresentMode present_mode_from(config::PresentMode present) {
  switch (present) {
    case config::PresentMode::vsync: return display::PresentMode::vsync;
    case config::PresentMode::mailbox: return display::PresentMode::mailbox;
    case config::PresentMode::immediate: return display::PresentMode::immediate;
  }
  return display::PresentMode::vsync;
}

void write_log(const DisplayLog& log, const std::string& line) {
  if (log.write) log.write(log.user, line);
  else std::fprintf(stderr, "%s\n", line.c_str());
}

Result<std::unique_ptr<display::Display>> open_headless(const DisplayOption& option, loop::Clock& clock,
                                                        std::int32_t width, std::int32_t height) {
  const display::DisplayDesc shared = display_desc_from(option.display);
  display::HeadlessDesc desc;
  desc.width = option.headless.width ? option.headless.width : width;
  desc.height = option.headless.height ? option.headless.height : height;
  desc.format = shared.format == PixelFormat::undefined ? PixelFormat::xrgb8888 : shared.format;
  desc.rotation = shared.rotation;
  desc.present = shared.present;
  desc.buffers = shared.buffers;
  desc.refresh_mhz = option.headless.refresh_mhz;
  desc.png_pattern = option.headless.png_pattern;
  desc.flip_timeout_ms = shared.flip_timeout_ms;
  desc.clock = &clock;
  Result<std::unique_ptr<display::HeadlessDisplay>> display = display::HeadlessDisplay::create(desc);
  if (!display) return display.error();
  return std::unique_ptr<display::Display>(std::move(*display));
}

#if FACET_HAVE_DRM
Result<std::unique_ptr<display::Display>> open_drm(const DisplayOption& option, const DisplayLog& log) {
  drm::DrmDisplayDesc desc;
  desc.display = display_desc_from(option.display);
  desc.atomic = option.drm.atomic == DrmAtomic::on    ? drm::AtomicUse::on
                : option.drm.atomic == DrmAtomic::off ? drm::AtomicUse::off
                                                      : drm::AtomicUse::automatic;
  desc.log = {log.write, log.user};
  desc.panel_orientation = option.display.panel_orientation;
  desc.hotplug = option.display.hotplug;
  desc.power_off = option.display.power_black ? drm::PowerOff::black : drm::PowerOff::dpms;
  desc.vt = option.display.vt ? vt::VtUse::automatic : vt::VtUse::off;
  Result<std::unique_ptr<drm::DrmDisplay>> display = drm::DrmDisplay::open(desc);
  if (!display) return display.error();
  return std::unique_ptr<display::Display>(std::move(*display));
}
#else
Result<std::unique_ptr<display::Display>> open_drm(const DisplayOption&, const DisplayLog&) {
  return make_error(ErrorCode::unsupported, "--display drm: this build has no DRM display (libdrm not found)");
}
#endif

#if FACET_HAVE_WINDOW
// The window display at the headless display's size rules: size=, else the
// tool's render size; mode=WxH gives the panel's mode instead.
Result<std::unique_ptr<display::Display>> open_window(const DisplayOption& option, std::int32_t width,
                                                      std::int32_t height) {
  window::WindowDisplayDesc desc;
  desc.display = display_desc_from(option.display);
  desc.width = option.headless.width ? option.headless.width : width;
  desc.height = option.headless.height ? option.headless.height : height;
  desc.scale = option.window.scale;
  desc.renderer = option.window.software ? window::WindowRenderer::software : window::WindowRenderer::automatic;
  desc.close_raises_sigterm = !option.window.hold;  // held: the close ends the hold instead
  Result<std::unique_ptr<window::WindowDisplay>> display = window::WindowDisplay::create(desc);
  if (!display) return display.error();
  return std::unique_ptr<display::Display>(std::move(*display));
}

Status hold_window(display::Display& display) {
  auto* window = dynamic_cast<window::WindowDisplay*>(&display);
  while (window && !window->close_requested()) {
    pollfd fd{window->event_fd(), POLLIN, 0};
    if (::poll(&fd, 1, -1) < 0 && errno != EINTR)
      return make_error(ErrorCode::device_lost, "window display: poll: " + std::string(std::strerror(errno)));
    if (Status dispatched = window->dispatch_events(); !dispatched) return dispatched;
  }
  return {};
}
#else
Status hold_window(display::Display&) { return {}; }

Result<std::unique_ptr<display::Display>> open_window(const DisplayOption&, std::int32_t, std::int32_t) {
  return make_error(ErrorCode::unsupported, "--display window: this build has no window display (SDL2 not found)");
}
#endif

#if FACET_HAVE_FBDEV
// The node named, where it is a framebuffer's; else /dev/fb0 (auto after a
// DRM card that did not open, say).
Result<std::unique_ptr<display::Display>> open_fbdev(const DisplayOption& option, loop::Clock& clock,
                                                     const DisplayLog& log) {
  fbdev::FbdevDisplayDesc desc;
  desc.display = display_desc_from(option.display);
  if (option.display.driver != config::DisplayDriver::fbdev && desc.display.device.rfind("/dev/fb", 0) != 0)
    desc.display.device.clear();
  desc.clock = &clock;
  desc.log = {log.write, log.user};
  Result<std::unique_ptr<fbdev::FbdevDisplay>> display = fbdev::FbdevDisplay::open(std::move(desc));
  if (!display) return display.error();
  return std::unique_ptr<display::Display>(std::move(*display));
}
#else
Result<std::unique_ptr<display::Display>> open_fbdev(const DisplayOption&, loop::Clock&, const DisplayLog&) {
  return make_error(ErrorCode::unsupported, "--display fbdev: this build has no fbdev display (FACET_WITH_FBDEV)");
}
#endif

// "drm:/dev/dri/card1", "fbdev:/dev/fb1": a path right after the head is the device.
bool is_device_shorthand(const config::SpecField& field, bool after_head) {
  return after_head && !field.has_name && field.value.rfind('/', 0) == 0;
}

}  // namespace

Result<DisplaySpecParts> split_display_spec(std::string_view spec) {
  Result<std::vector<config::SpecField>> fields = config::split_spec(spec);
  if (!fields) return make_error(fields.code(), "--display: " + fields.error().message);
  DisplaySpecParts parts;
  for (std::size_t index = 0; index < fields->size(); ++index) {
    config::SpecField field = (*fields)[index];
    if (is_device_shorthand(field, index == 1)) {
      field.has_name = true;
      field.name = "device";
    }
    if (field.has_name) {
      Result<bool> taken = take_headless_key(field, parts.headless);
      if (!taken) return taken.error();
      if (*taken) continue;
      Result<bool> drm = take_drm_key(field, parts.drm);
      if (!drm) return drm.error();
      if (*drm) continue;
      Result<bool> window = take_window_key(field, parts.window);
      if (!window) return window.error();
      if (*window) continue;
      if (Status known = check_known_key(field); !known) return known.error();
    }
    if (!parts.config_spec.empty()) parts.config_spec += ':';
    parts.config_spec += field.has_name ? field.name + "=" + spec_quoted(field.value) : spec_quoted(field.value);
  }
  return parts;
}

Result<DisplayOption> parse_display_option(std::string_view spec, const config::DisplayConfig& base) {
  Result<DisplaySpecParts> parts = split_display_spec(spec);
  if (!parts) return parts.error();
  config::ResolvedConfig resolved;
  resolved.config.display = base;
  const config::ValueOrigin origin{config::OriginKind::command_line, "--display", {}};
  if (!parts->config_spec.empty())
    if (Status applied = config::apply_section_spec(resolved, "display", parts->config_spec, origin); !applied)
      return applied.error();
  return DisplayOption{resolved.config.display, parts->headless, parts->drm, parts->window};
}

display::DisplayDesc display_desc_from(const config::DisplayConfig& display) {
  display::DisplayDesc desc;
  desc.device = display.device;
  desc.connector = display.connector;
  desc.mode = mode_request_from(display.mode);
  desc.rotation = display.rotation;
  desc.format = display.format;
  desc.present = present_mode_from(display.present);
  desc.buffers = display.buffers;
  return desc;
}

Result<std::unique_ptr<display::Display>> open_display(const DisplayOption& option, loop::Clock& clock,
                                                       std::int32_t width, std::int32_t height, const DisplayLog& log) {
  switch (option.display.driver) {
    case config::DisplayDriver::headless: return open_headless(option, clock, width, height);
    case config::DisplayDriver::drm: return open_drm(option, log);
    case config::DisplayDriver::fbdev: return open_fbdev(option, clock, log);
    case config::DisplayDriver::automatic: {
      Result<std::unique_ptr<display::Display>> drm = open_drm(option, log);
      if (drm) return drm;
      Result<std::unique_ptr<display::Display>> fb = open_fbdev(option, clock, log);
      if (fb) return fb;
      write_log(log, "display: no DRM display (" + drm.error().message + "); no fbdev display (" + fb.error().message +
                         "); drawing headless");
      return open_headless(option, clock, width, height);
    }
    case config::DisplayDriver::window: return open_window(option, width, height);
  }
  return make_error(ErrorCode::unsupported,
                    "--display " + std::string(config::name_of(option.display.driver)) +
                        ": this build has no such display driver (headless, drm, fbdev, window)");
}

Status hold_display(display::Display& display, const DisplayOption& option) {
  return option.window.hold ? hold_window(display) : Status{};
}

std::string describe_display(const display::DisplayInfo& info) {
  char line[320];
  const char* format = pixel_format_name(info.format);
  std::snprintf(line, sizeof line,
                "display: %s (%s%s%s): %dx%d %s, rotation %d, %u.%03u Hz, %s, %d buffers x %zu bytes + shadow %zu "
                "bytes = %zu bytes",
                info.driver.c_str(), info.device.c_str(), info.connector.empty() ? "" : ", ", info.connector.c_str(),
                info.width, info.height, format ? format : "?", rotation_degrees(info.rotation),
                info.refresh_mhz / 1000, info.refresh_mhz % 1000, display::present_mode_name(info.present),
                info.buffer_count, info.bytes_per_buffer, info.shadow_bytes, info.memory_bytes());
  return line;
}

}  // namespace facet::apps
