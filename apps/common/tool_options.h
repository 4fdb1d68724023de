// Option values every facet-* tool parses the same way: a size "WxH", a pixel
// format name, the output options, and the backend names.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "backends/soft/soft_backend.h"
#include "runtime/backend/backend.h"
#include "runtime/backend/pixel_format.h"
#include "runtime/core/error.h"

namespace facet::apps {

struct Size {
  std::int32_t width = 0, height = 0;
};

// "320x240" (or "320X240"): both numbers in 1..8192, the largest viewport a
// backend accepts. nullopt for anything else.
std::optional<Size> parse_size(std::string_view text);

// The pixel formats a tool can render into, in the order --help lists them.
std::span<const PixelFormat> render_formats();
// "XRGB8888, ARGB8888, ..." for messages and help text.
std::string render_format_names(std::string_view separator = ", ");
// A format of render_formats() by its name, case-insensitive.
std::optional<PixelFormat> parse_render_format(std::string_view name);

// --shading: "material" (each material's own), "gouraud" or "phong" (every lit,
// non-flat material), as FrameDesc::shading_override. nullopt for anything else.
std::optional<ShadingOverride> parse_shading(std::string_view name);

// --visibility: "full"; "band:N" with N rows a band (1..8192); "scanline"
// (one row a band) or "scanline:N": into SoftBackendDesc's visibility and
// band_lines. nullopt for anything else.
struct VisibilityOption {
  soft::Visibility mode = soft::Visibility::full;
  std::uint32_t band_lines = 16;
};
std::optional<VisibilityOption> parse_visibility(std::string_view text);
// The name parse_visibility reads back.
std::string visibility_name(const VisibilityOption& v);

// --aa: "none", "2x2" or "4x4" (FrameDesc::anti_aliasing). nullopt for anything else.
std::optional<AntiAliasing> parse_anti_aliasing(std::string_view text);
const char* anti_aliasing_name(AntiAliasing aa);

// --depth: "d32" or "d16", the depth buffer's format (DepthFormat). nullopt for anything else.
std::optional<DepthFormat> parse_depth_format(std::string_view text);

// --rotate: 0, 90, 180 or 270. nullopt for anything else.
std::optional<Rotation> parse_rotation(std::string_view text);

// Backend names a tool accepts on its command line: soft, gles2 (tool_backend.h
// makes them, where the build has them).
std::span<const char* const> backend_names();

}  // namespace facet::apps
