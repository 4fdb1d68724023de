#include "backends/display/display.h"

#include <charconv>

namespace facet::display {
namespace {

constexpr std::int32_t max_mode_side = 16384;
constexpr std::int32_t max_refresh_hz = 1000;

// A decimal number in [1, max] that fills all of text.
std::optional<std::int32_t> parse_count(std::string_view text, std::int32_t max) {
  std::int32_t value = 0;
  const char* end = text.data() + text.size();
  const auto [last, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc{} || last != end || value < 1 || value > max) return std::nullopt;
  return value;
}

Error bad_mode(std::string_view text) {
  return make_error(ErrorCode::invalid_argument,
                    "display mode \"" + std::string(text) +
                        "\": expected preferred, current, WxH or WxH@Hz (sides 1..16384, rate 1..1000)");
}

}  // namespace

const char* present_mode_name(PresentMode mode) {
  switch (mode) {
    case PresentMode::vsync: return "vsync";
    case PresentMode::mailbox: return "mailbox";
    case PresentMode::immediate: return "immediate";
  }
  return "unknown";
}

std::optional<PresentMode> parse_present_mode(std::string_view name) {
  for (PresentMode mode : {PresentMode::vsync, PresentMode::mailbox, PresentMode::immediate})
    if (name == present_mode_name(mode)) return mode;
  return std::nullopt;
}

Result<ModeRequest> parse_mode_request(std::string_view text) {
  if (text == "preferred") return ModeRequest{};
  if (text == "current") return ModeRequest{ModeRequest::Kind::current};
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos) return bad_mode(text);
  const std::size_t at = text.find('@', x);
  const std::string_view height_text = text.substr(x + 1, at == std::string_view::npos ? text.npos : at - x - 1);
  const std::optional<std::int32_t> width = parse_count(text.substr(0, x), max_mode_side);
  const std::optional<std::int32_t> height = parse_count(height_text, max_mode_side);
  std::optional<std::int32_t> refresh = 0;
  if (at != std::string_view::npos) refresh = parse_count(text.substr(at + 1), max_refresh_hz);
  if (!width || !height || !refresh) return bad_mode(text);
  return ModeRequest{ModeRequest::Kind::size, *width, *height, *refresh};
}

std::string mode_request_text(const ModeRequest& mode) {
  switch (mode.kind) {
    case ModeRequest::Kind::preferred: return "preferred";
    case ModeRequest::Kind::current: return "current";
    case ModeRequest::Kind::size: break;
  }
  std::string text = std::to_string(mode.width) + "x" + std::to_string(mode.height);
  if (mode.refresh_hz > 0) text += "@" + std::to_string(mode.refresh_hz);
  return text;
}

Status validate_display_desc(const DisplayDesc& desc) {
  if (desc.buffers != 2 && desc.buffers != 3)
    return make_error(ErrorCode::invalid_argument,
                      "display buffers " + std::to_string(desc.buffers) + ": expected 2 or 3");
  if (desc.format != PixelFormat::undefined && !pixel_format_name(desc.format))
    return make_error(ErrorCode::invalid_argument, "display format: not a pixel format facet knows");
  if (desc.flip_timeout_ms < 1 || desc.flip_timeout_ms > 60000)
    return make_error(ErrorCode::invalid_argument,
                      "display flip_timeout_ms " + std::to_string(desc.flip_timeout_ms) + ": expected 1..60000");
  return {};
}

Status Display::set_power(bool) {
  return Error{ErrorCode::unsupported, "display '" + info().driver + "' cannot turn its output off"};
}

}  // namespace facet::display
