// The names of DeviceConfig's enumerations in JSON, FACET_* variables and flags:
// one table an enumeration, read and written through the same entries.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "runtime/config/device_config.h"

namespace facet::config {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

std::span<const EnumName<DisplayDriver>> enum_names(DisplayDriver);
std::span<const EnumName<PresentMode>> enum_names(PresentMode);
std::span<const EnumName<RendererBackend>> enum_names(RendererBackend);
std::span<const EnumName<LogLevel>> enum_names(LogLevel);
std::span<const EnumName<GpioRole>> enum_names(GpioRole);
std::span<const EnumName<GpioBias>> enum_names(GpioBias);
std::span<const EnumName<GpioStep>> enum_names(GpioStep);

template <class E>
std::string_view name_of(E value) {
  for (const EnumName<E>& entry : enum_names(E{}))
    if (entry.value == value) return entry.name;
  return {};
}

template <class E>
std::optional<E> value_named(std::string_view name) {
  for (const EnumName<E>& entry : enum_names(E{}))
    if (entry.name == name) return entry.value;
  return std::nullopt;
}

}  // namespace facet::config
