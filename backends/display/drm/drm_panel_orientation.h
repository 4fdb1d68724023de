// The turn the DRM display draws with: the connector's "panel orientation"
// (an enum property the kernel sets from its quirk tables or a panel's device
// tree "rotation", drm_connector.c: "Normal", "Upside Down", "Left Side Up",
// "Right Side Up") combined with the configured display.rotation. The
// property is read through ConnectorProperties, a seam: the card by default,
// a table in tests (vkms lists no such property).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "runtime/backend/rotation.h"
#include "runtime/core/error.h"

namespace facet::drm {

// Where a connector's enum properties are read from.
struct ConnectorProperties {
  // The name of the current value of the connector's enum property `name`
  // ("Left Side Up"); nullopt where the connector has no such property.
  // Null: read from the card (card_enum_value).
  std::optional<std::string> (*enum_value)(void* user, std::uint32_t connector, const char* name) = nullptr;
  void* user = nullptr;
};

// The current value's name of an enum property of a KMS object
// (drmModeObjectGetProperties, drmModeGetProperty's enums); nullopt where the
// object has no property of that name or it is not an enum.
std::optional<std::string> card_enum_value(int fd, std::uint32_t object, std::uint32_t object_type, const char* name);

// The turn facet draws with for a panel mounted that way: the content is
// turned against the panel's turn, so "Right Side Up" (the panel turned a
// quarter counter-clockwise in its casing) is cw90 and "Left Side Up" cw270.
// unsupported naming the value for any other text.
Result<Rotation> panel_orientation_rotation(std::string_view value);

// The panel's turn followed by the configured one: degrees added modulo 360.
Rotation combine_rotations(Rotation panel, Rotation configured);

struct OutputRotation {
  Rotation rotation = Rotation::none;  // what the display draws with
  std::string panel;                   // the property's value as read; empty: none, or not honoured
};

// The rotation of `connector`: the configured one combined with its panel
// orientation when `honour_panel` (an unknown value is ignored, in `note`).
OutputRotation output_rotation(const ConnectorProperties& properties, std::uint32_t connector, Rotation configured,
                               bool honour_panel, std::string& note);

}  // namespace facet::drm
