// facet-render's and facet-bench's --display SPEC (CLI11): the display spec of
// display_option.h, whose headless keys (png, refresh, size) are the tool's and
// whose other keys go into the device configuration as the configuration's own
// --display section flag would put them (origin "flag --display"), so that the
// precedence (flag > FACET_DISPLAY > --config file > default) and
// --print-config stay the configuration's. A tool draws to a display when
// --display is given or the configuration names a driver other than auto.
#pragma once

#include <optional>
#include <string>

#include "apps/common/config_cli.h"
#include "apps/common/tool_display.h"
#include "runtime/config/device_config.h"
#include "runtime/core/error.h"

namespace CLI {
class App;
}

namespace facet::apps {

struct DisplayFlag {
  std::string spec;
  bool given = false;
  HeadlessOptions headless;  // filled by apply_display_flag
  DrmOptions drm;            // filled by apply_display_flag
  WindowOptions window;      // filled by apply_display_flag
};

// Adds --display SPEC to `app`, writing into `flag`, which must outlive the parse.
void add_display_flag(CLI::App& app, DisplayFlag& flag);

// After parsing: the spec's configuration part appended to `config`'s section
// specs, its headless and DRM keys into flag.headless and flag.drm. invalid_argument naming the key
// (an unknown one with the nearest key, headless ones included).
Status apply_display_flag(DisplayFlag& flag, ConfigOptions& config);

// The display the tool draws to, from the resolved display section: nullopt
// when --display was not given and the configuration's driver is auto.
std::optional<ToolDisplay> tool_display_from(const DisplayFlag& flag, const config::DisplayConfig& display);

}  // namespace facet::apps
