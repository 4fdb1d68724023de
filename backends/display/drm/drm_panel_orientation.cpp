// The panel orientation property and the display's turn (drm_panel_orientation.h).
#include "backends/display/drm/drm_panel_orientation.h"

#include <xf86drmMode.h>

#include <cstring>

namespace facet::drm {

namespace {

// The name of `value` among an enum property's enums; nullopt if it is none of them.
std::optional<std::string> enum_name(const drmModePropertyRes& property, std::uint64_t value) {
  for (int i = 0; i < property.count_enums; ++i) {
    if (property.enums[i].value == value) return std::string(property.enums[i].name);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> card_enum_value(int fd, std::uint32_t object, std::uint32_t object_type, const char* name) {
  drmModeObjectProperties* properties = drmModeObjectGetProperties(fd, object, object_type);
  if (properties == nullptr) return std::nullopt;
  std::optional<std::string> found;
  for (std::uint32_t i = 0; i < properties->count_props && !found; ++i) {
    drmModePropertyRes* property = drmModeGetProperty(fd, properties->props[i]);
    if (property == nullptr) continue;
    if (std::strcmp(property->name, name) == 0 && drm_property_type_is(property, DRM_MODE_PROP_ENUM)) {
      found = enum_name(*property, properties->prop_values[i]);
    }
    drmModeFreeProperty(property);
  }
  drmModeFreeObjectProperties(properties);
  return found;
}

Result<Rotation> panel_orientation_rotation(std::string_view value) {
  if (value == "Normal") return Rotation::none;
  if (value == "Upside Down") return Rotation::cw180;
  if (value == "Right Side Up") return Rotation::cw90;
  if (value == "Left Side Up") return Rotation::cw270;
  return make_error(ErrorCode::unsupported, "panel orientation \"" + std::string(value) +
                                                "\": expected Normal, Upside Down, Left Side Up or Right Side Up");
}

Rotation combine_rotations(Rotation panel, Rotation configured) {
  return static_cast<Rotation>((static_cast<int>(panel) + static_cast<int>(configured)) % 4);
}

OutputRotation output_rotation(const ConnectorProperties& properties, std::uint32_t connector, Rotation configured,
                               bool honour_panel, std::string& note) {
  OutputRotation result{configured, {}};
  if (!honour_panel || properties.enum_value == nullptr) return result;
  const std::optional<std::string> value = properties.enum_value(properties.user, connector, "panel orientation");
  if (!value) return result;
  const Result<Rotation> panel = panel_orientation_rotation(*value);
  if (!panel) {
    note = panel.error().message + ": ignored";
    return result;
  }
  result.panel = *value;
  result.rotation = combine_rotations(*panel, configured);
  return result;
}

}  // namespace facet::drm
