#include "runtime/config/config_enum_names.h"

namespace facet::config {
namespace {

const EnumName<DisplayDriver> display_drivers[] = {{DisplayDriver::automatic, "auto"},
                                                   {DisplayDriver::drm, "drm"},
                                                   {DisplayDriver::fbdev, "fbdev"},
                                                   {DisplayDriver::window, "window"},
                                                   {DisplayDriver::headless, "headless"}};
const EnumName<PresentMode> present_modes[] = {
    {PresentMode::vsync, "vsync"}, {PresentMode::mailbox, "mailbox"}, {PresentMode::immediate, "immediate"}};
const EnumName<RendererBackend> renderer_backends[] = {
    {RendererBackend::automatic, "auto"}, {RendererBackend::soft, "soft"}, {RendererBackend::gles2, "gles2"}};
const EnumName<LogLevel> log_levels[] = {{LogLevel::off, "off"},
                                         {LogLevel::error, "error"},
                                         {LogLevel::warn, "warn"},
                                         {LogLevel::info, "info"},
                                         {LogLevel::debug, "debug"}};
const EnumName<GpioRole> gpio_roles[] = {
    {GpioRole::key, "key"}, {GpioRole::encoder, "encoder"}, {GpioRole::led, "led"}};
const EnumName<GpioBias> gpio_biases[] = {{GpioBias::as_is, "as-is"},
                                          {GpioBias::disable, "disable"},
                                          {GpioBias::pull_up, "pull-up"},
                                          {GpioBias::pull_down, "pull-down"}};
const EnumName<GpioStep> gpio_steps[] = {{GpioStep::full, "full"}, {GpioStep::half, "half"}};

}  // namespace

std::span<const EnumName<DisplayDriver>> enum_names(DisplayDriver) { return display_drivers; }
std::span<const EnumName<PresentMode>> enum_names(PresentMode) { return present_modes; }
std::span<const EnumName<RendererBackend>> enum_names(RendererBackend) { return renderer_backends; }
std::span<const EnumName<LogLevel>> enum_names(LogLevel) { return log_levels; }
std::span<const EnumName<GpioRole>> enum_names(GpioRole) { return gpio_roles; }
std::span<const EnumName<GpioBias>> enum_names(GpioBias) { return gpio_biases; }
std::span<const EnumName<GpioStep>> enum_names(GpioStep) { return gpio_steps; }

}  // namespace facet::config
