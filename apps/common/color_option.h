// A colour on a facet-* tool's command line, as hexadecimal digits (the --background
// of facet-render): RRGGBB or RRGGBBAA, the value written unchanged in the output's
// encoding (ClearDesc::color_value), so no colour space is implied.
#pragma once

#include <optional>
#include <string_view>

#include "runtime/backend/pixel_format.h"

namespace facet::apps {

// "ff8000" or "FF800080": six or eight hex digits, either case; alpha FF when six.
// nullopt for anything else (a leading '#' or "0x" included).
std::optional<Rgba8> parse_hex_color(std::string_view text);

}  // namespace facet::apps
