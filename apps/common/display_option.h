// The display a facet-* tool draws to, from a --display spec and the device
// configuration's display section: "headless", "headless:png=out/frame_%04d.png",
// "drm:device=/dev/dri/by-path/platform-gpu-card:connector=HDMI-A-1:mode=800x480@60".
// The spec's head is the driver; its keys are the configuration's display keys
// (device, connector, mode, rotation, format, present, buffers: facet::config
// parses them, docs/CONFIG.md) and the headless driver's own:
//   png=PATTERN    write each presented frame as a PNG file (frame_%04d.png)
//   refresh=HZ     the simulated refresh rate, 1..1000 (default 60)
//   size=WxH       the logical size (default: the size the tool renders at)
// and the DRM driver's:
//   atomic=auto|on|off  atomic commits where the card has them (auto, the
//                       default), atomic or fail (on), legacy page flips (off)
// and the window driver's (the desktop simulator, an SDL2 window; size= gives
// its logical size too):
//   scale=N        window pixels per panel pixel, 1..8 (default 1)
//   renderer=auto|software  SDL's first working renderer (auto, the default;
//                  OpenGL on a desktop) or its software one (the same bytes
//                  on every machine)
//   hold=on|off    after the tool's last frame, keep the window until it is
//                  closed (hold_display); off (the default): a close during
//                  the frames ends the tool as SIGTERM does
// A path right after the head is the device: "fbdev:/dev/fb1", "drm:/dev/dri/card1".
// Opening switches on the driver: headless always, drm where the build has
// libdrm (FACET_HAVE_DRM), fbdev where it has the fbdev display
// (FACET_HAVE_FBDEV: the device, /dev/fb0 without one), window where it has
// SDL2 (FACET_HAVE_WINDOW), auto the DRM display where one opens, else the
// fbdev display where one opens, else headless.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "backends/display/display.h"
#include "runtime/config/device_config.h"
#include "runtime/core/error.h"
#include "runtime/loop/clock.h"

namespace facet::apps {

struct HeadlessOptions {
  std::string png_pattern;             // empty: frames stay in memory
  std::uint32_t refresh_mhz = 60000;   // millihertz
  std::int32_t width = 0, height = 0;  // 0 x 0: the tool's render size
};

enum class DrmAtomic { automatic, on, off };

struct DrmOptions {
  DrmAtomic atomic = DrmAtomic::automatic;
};

struct WindowOptions {
  std::int32_t scale = 1;  // window pixels per panel pixel
  bool software = false;   // renderer=software
  bool hold = false;       // hold=on
};

struct DisplayOption {
  config::DisplayConfig display;  // the configuration's display section, with the spec's keys laid over it
  HeadlessOptions headless;
  DrmOptions drm;
  WindowOptions window;
};

// A spec cut into the headless and DRM drivers' keys and the rest, which is the
// configuration's: config_spec is a spec facet::config takes (the head and
// the other keys, quoted), for a tool that lays --display over the
// configuration through facet::config's own flags.
struct DisplaySpecParts {
  std::string config_spec;
  HeadlessOptions headless;
  DrmOptions drm;
  WindowOptions window;
};
Result<DisplaySpecParts> split_display_spec(std::string_view spec);

// The spec laid over `base` (the resolved configuration's display section).
// invalid_argument naming the key and the flag for anything malformed.
Result<DisplayOption> parse_display_option(std::string_view spec, const config::DisplayConfig& base = {});

// The display interface's settings from the configuration's display section.
display::DisplayDesc display_desc_from(const config::DisplayConfig& display);

// Opens the display the option names; width x height is the tool's render
// size, the headless display's unless size= gives one. `clock` drives the
// headless display's simulated flips (the fbdev display's pacing where its
// vsync wait fails) and must outlive it. unsupported for a driver this build
// has no code for (drm without libdrm; fbdev without FACET_WITH_FBDEV; window
// without SDL2).
// `log` receives a line for each choice and fallback (nullptr: stderr).
struct DisplayLog {
  void (*write)(void* user, std::string_view line) = nullptr;
  void* user = nullptr;
};
Result<std::unique_ptr<display::Display>> open_display(const DisplayOption& option, loop::Clock& clock,
                                                       std::int32_t width, std::int32_t height,
                                                       const DisplayLog& log = {});

// With hold=on in `option` and a window display: waits, asleep in poll() on
// its X connection, until its window is closed. Otherwise returns at once.
Status hold_display(display::Display& display, const DisplayOption& option);

// One line for the tools' reports: driver, device, size, format, refresh,
// buffers and the memory they hold (buffers x bytes each + shadow).
std::string describe_display(const display::DisplayInfo& info);

}  // namespace facet::apps
