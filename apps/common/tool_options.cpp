#include "apps/common/tool_options.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <string>

#include "backends/soft/soft_backend.h"
#include "runtime/backend/validate.h"

namespace facet::apps {
namespace {

constexpr std::array<PixelFormat, 6> formats = {PixelFormat::xrgb8888, PixelFormat::argb8888, PixelFormat::abgr8888,
                                                PixelFormat::rgb565,   PixelFormat::bgr565,   PixelFormat::rgb565_be};
constexpr std::array<const char*, 2> backends = {"soft", "gles2"};

std::optional<std::int32_t> parse_edge(std::string_view text) {
  std::int32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  if (value < 1 || value > max_viewport_size) return std::nullopt;
  return value;
}

}  // namespace

std::optional<Size> parse_size(std::string_view text) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) return std::nullopt;
  const auto width = parse_edge(text.substr(0, x));
  const auto height = parse_edge(text.substr(x + 1));
  if (!width || !height) return std::nullopt;
  return Size{*width, *height};
}

std::span<const PixelFormat> render_formats() { return formats; }

std::string render_format_names(std::string_view separator) {
  std::string names;
  for (PixelFormat format : formats) {
    if (!names.empty()) names += separator;
    names += pixel_format_name(format);
  }
  return names;
}

std::optional<PixelFormat> parse_render_format(std::string_view name) {
  const std::optional<PixelFormat> format = parse_pixel_format(name);
  if (!format || std::find(formats.begin(), formats.end(), *format) == formats.end()) return std::nullopt;
  return format;
}

std::optional<ShadingOverride> parse_shading(std::string_view name) {
  if (name == "material") return ShadingOverride::none;
  if (name == "gouraud") return ShadingOverride::gouraud;
  if (name == "phong") return ShadingOverride::phong;
  return std::nullopt;
}

std::optional<VisibilityOption> parse_visibility(std::string_view text) {
  if (text == "full") return VisibilityOption{};
  if (text == "scanline") return VisibilityOption{soft::Visibility::scanline, 1};
  constexpr std::string_view band = "band:", scanline = "scanline:";
  const bool banded = text.starts_with(band);
  if (!banded && !text.starts_with(scanline)) return std::nullopt;
  const std::optional<std::int32_t> lines = parse_edge(text.substr(banded ? band.size() : scanline.size()));
  if (!lines) return std::nullopt;
  return VisibilityOption{banded ? soft::Visibility::band : soft::Visibility::scanline, std::uint32_t(*lines)};
}

std::string visibility_name(const VisibilityOption& v) {
  switch (v.mode) {
    case soft::Visibility::full: return "full";
    case soft::Visibility::band: return "band:" + std::to_string(v.band_lines);
    case soft::Visibility::scanline: return v.band_lines == 1 ? "scanline" : "scanline:" + std::to_string(v.band_lines);
  }
  return "full";
}

std::optional<AntiAliasing> parse_anti_aliasing(std::string_view text) {
  if (text == "none") return AntiAliasing::none;
  if (text == "2x2") return AntiAliasing::grid2x2;
  if (text == "4x4") return AntiAliasing::grid4x4;
  return std::nullopt;
}

const char* anti_aliasing_name(AntiAliasing aa) {
  switch (aa) {
    case AntiAliasing::none: return "none";
    case AntiAliasing::grid2x2: return "2x2";
    case AntiAliasing::grid4x4: return "4x4";
  }
  return "none";
}

std::optional<DepthFormat> parse_depth_format(std::string_view text) {
  if (text == "d32") return DepthFormat::d32;
  if (text == "d16") return DepthFormat::d16;
  return std::nullopt;
}

std::optional<Rotation> parse_rotation(std::string_view text) {
  int degrees = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), degrees);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return rotation_from_degrees(degrees);
}

std::span<const char* const> backend_names() { return backends; }

}  // namespace facet::apps
