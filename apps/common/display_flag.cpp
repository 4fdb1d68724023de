#include "apps/common/display_flag.h"

#include <CLI/CLI.hpp>

namespace facet::apps {

void add_display_flag(CLI::App& app, DisplayFlag& flag) {
  app.add_option("--display", flag.spec,
                 "draw to a display: headless[:png=PATTERN][:refresh=HZ][:size=WxH], "
                 "drm[:device=PATH][:connector=NAME][:mode=preferred|current|WxH[@HZ]], fbdev[:/dev/fbN], "
                 "window[:scale=N][:size=WxH][:renderer=auto|software][:hold=on] "
                 "(a desktop window), or auto (drm, else fbdev, else "
                 "headless), with the display keys rotation, format, present, buffers too; as FACET_DISPLAY")
      ->type_name("SPEC")
      ->expected(1)
      ->allow_extra_args(false)
      ->each([&flag](const std::string&) { flag.given = true; });
}

Status apply_display_flag(DisplayFlag& flag, ConfigOptions& config) {
  if (!flag.given) return {};
  Result<DisplaySpecParts> parts = split_display_spec(flag.spec);
  if (!parts) return parts.error();
  flag.headless = parts->headless;
  flag.drm = parts->drm;
  flag.window = parts->window;
  if (!parts->config_spec.empty()) config.section_specs.emplace_back("display", parts->config_spec);
  return {};
}

std::optional<ToolDisplay> tool_display_from(const DisplayFlag& flag, const config::DisplayConfig& display) {
  if (!flag.given && display.driver == config::DisplayDriver::automatic) return std::nullopt;
  ToolDisplay tool;
  tool.option = {display, flag.headless, flag.drm, flag.window};
  return tool;
}

}  // namespace facet::apps
