// DRM cards through libdrm (drm_probe.h): drmModeGetResources, each
// connector's modes and physical size, its "panel orientation" enum property
// and its EDID blob; sysfs's connector folders where the ioctls cannot run.
#include "backends/probe/drm_probe.h"

#include <fcntl.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>

#include "backends/probe/edid.h"
#include "backends/probe/probe_files.h"

namespace facet::probe {

namespace {

struct ResourcesDeleter {
  void operator()(drmModeRes* resources) const { drmModeFreeResources(resources); }
};
struct ConnectorDeleter {
  void operator()(drmModeConnector* connector) const { drmModeFreeConnector(connector); }
};
struct PropertiesDeleter {
  void operator()(drmModeObjectProperties* properties) const { drmModeFreeObjectProperties(properties); }
};
struct PropertyDeleter {
  void operator()(drmModePropertyRes* property) const { drmModeFreeProperty(property); }
};
struct VersionDeleter {
  void operator()(drmVersion* version) const { drmFreeVersion(version); }
};
struct BlobDeleter {
  void operator()(drmModePropertyBlobRes* blob) const { drmModeFreePropertyBlob(blob); }
};

// The kernel's connector name: its type's name and its number of that type,
// as /sys/class/drm/card0-HDMI-A-1 spells it.
std::string connector_name(const drmModeConnector& connector) {
  const char* type = drmModeGetConnectorTypeName(connector.connector_type);
  return std::string(type != nullptr ? type : "Unknown") + "-" + std::to_string(connector.connector_type_id);
}

const char* status_name(drmModeConnection connection) {
  switch (connection) {
    case DRM_MODE_CONNECTED: return "connected";
    case DRM_MODE_DISCONNECTED: return "disconnected";
    default: return "unknown";
  }
}

DrmMode mode_of(const drmModeModeInfo& info) {
  DrmMode mode;
  mode.name = std::string(info.name, strnlen(info.name, sizeof info.name));
  mode.width = info.hdisplay;
  mode.height = info.vdisplay;
  mode.refresh_hz = info.vrefresh;
  mode.preferred = (info.type & DRM_MODE_TYPE_PREFERRED) != 0;
  return mode;
}

// The name of an enum property's current value.
std::string enum_value_name(const drmModePropertyRes& property, std::uint64_t value) {
  for (int i = 0; i < property.count_enums; ++i) {
    if (property.enums[i].value == value) return property.enums[i].name;
  }
  return "";
}

void apply_edid(DrmConnector& connector, std::span<const std::uint8_t> bytes) {
  const EdidSummary edid = parse_edid(bytes);
  if (!edid.valid) return;
  connector.monitor_name = edid.monitor_name;
  // The connector's own size (from the driver or the EDID's detailed timing) wins.
  if (connector.width_mm == 0) connector.width_mm = edid.width_mm;
  if (connector.height_mm == 0) connector.height_mm = edid.height_mm;
}

// "panel orientation" (drm_connector.c: drm_connector_set_panel_orientation),
// "DPMS" (every connector has one: On, Standby, Suspend, Off) and "EDID" (a
// blob property the kernel sets on every connector it reads one from).
void read_connector_properties(int fd, std::uint32_t id, DrmConnector& connector) {
  std::unique_ptr<drmModeObjectProperties, PropertiesDeleter> properties(
      drmModeObjectGetProperties(fd, id, DRM_MODE_OBJECT_CONNECTOR));
  if (!properties) return;
  for (std::uint32_t i = 0; i < properties->count_props; ++i) {
    std::unique_ptr<drmModePropertyRes, PropertyDeleter> property(drmModeGetProperty(fd, properties->props[i]));
    if (!property) continue;
    const std::string name = property->name;
    const std::uint64_t value = properties->prop_values[i];
    if (name == "panel orientation" && drm_property_type_is(property.get(), DRM_MODE_PROP_ENUM)) {
      connector.panel_orientation = enum_value_name(*property, value);
    } else if (name == "DPMS" && drm_property_type_is(property.get(), DRM_MODE_PROP_ENUM)) {
      connector.dpms = enum_value_name(*property, value);
    } else if (name == "EDID" && value != 0) {
      std::unique_ptr<drmModePropertyBlobRes, BlobDeleter> blob(
          drmModeGetPropertyBlob(fd, static_cast<std::uint32_t>(value)));
      if (blob && blob->data != nullptr) {
        apply_edid(connector, {static_cast<const std::uint8_t*>(blob->data), blob->length});
      }
    }
  }
}

DrmConnector connector_by_ioctl(int fd, std::uint32_t id) {
  DrmConnector connector;
  std::unique_ptr<drmModeConnector, ConnectorDeleter> info(drmModeGetConnector(fd, id));
  if (!info) {
    connector.name = "connector " + std::to_string(id);
    connector.status = "unknown";
    return connector;
  }
  connector.name = connector_name(*info);
  connector.status = status_name(info->connection);
  connector.width_mm = info->mmWidth;
  connector.height_mm = info->mmHeight;
  for (int i = 0; i < info->count_modes; ++i) connector.modes.push_back(mode_of(info->modes[i]));
  read_connector_properties(fd, id, connector);
  return connector;
}

// True when the ioctls answered; else `card.error` says which failed.
bool probe_by_ioctl(DrmCard& card) {
  const DeviceFd fd(card.path, O_RDWR);
  if (!fd.valid()) {
    card.error = fd.error();
    return false;
  }
  // The driver's own name: vkms has no driver link in sysfs (it binds no platform driver).
  std::unique_ptr<drmVersion, VersionDeleter> version(drmGetVersion(fd.get()));
  if (version && version->name != nullptr) card.driver = std::string(version->name, version->name_len);
  std::unique_ptr<drmModeRes, ResourcesDeleter> resources(drmModeGetResources(fd.get()));
  if (!resources) {
    card.error = errno_text("DRM_IOCTL_MODE_GETRESOURCES", errno);
    return false;
  }
  for (int i = 0; i < resources->count_connectors; ++i) {
    card.connectors.push_back(connector_by_ioctl(fd.get(), resources->connectors[i]));
  }
  return true;
}

// One mode of sysfs's "modes" file: "1024x768", possibly with an "i" for interlaced.
DrmMode mode_of_line(const std::string& line) {
  DrmMode mode;
  mode.name = line;
  unsigned int width = 0, height = 0;
  if (std::sscanf(line.c_str(), "%ux%u", &width, &height) == 2) {
    mode.width = width;
    mode.height = height;
  }
  return mode;
}

DrmConnector connector_from_sysfs(const std::string& folder, const std::string& name) {
  DrmConnector connector;
  connector.name = name;
  connector.status = read_attribute(folder + "/status").value_or("unknown");
  std::istringstream modes(read_attribute(folder + "/modes").value_or(""));
  for (std::string line; std::getline(modes, line);) {
    if (!line.empty()) connector.modes.push_back(mode_of_line(line));
  }
  // The kernel lists the modes sorted, the preferred one first (drm_modes.c:
  // drm_mode_sort); sysfs does not mark it otherwise.
  if (!connector.modes.empty()) connector.modes.front().preferred = true;
  // An EDID is at most 256 blocks of 128 bytes (its extension count is one byte).
  const std::string edid = read_bytes(folder + "/edid", 256 * 128).value_or("");
  apply_edid(connector, {reinterpret_cast<const std::uint8_t*>(edid.data()), edid.size()});
  return connector;
}

void probe_by_sysfs(const ProbeRoots& roots, DrmCard& card) {
  card.source = source_sysfs;
  const std::string card_name = base_name(card.path);
  const std::string folder = roots.sys + "/class/drm";
  for (const std::string& entry : entries_with_prefix(folder, card_name + "-")) {
    card.connectors.push_back(connector_from_sysfs(folder + "/" + entry, entry.substr(card_name.size() + 1)));
  }
}

}  // namespace

std::vector<DrmCard> probe_drm_cards(const ProbeRoots& roots) {
  std::vector<DrmCard> cards;
  for (const DeviceNode& node : device_nodes(roots.dev + "/dri", "card", roots.dev + "/dri/by-path")) {
    DrmCard card;
    card.path = node.path;
    card.by_path = node.by_path;
    if (!probe_by_ioctl(card)) probe_by_sysfs(roots, card);
    if (card.driver.empty())
      card.driver = link_target_name(roots.sys + "/class/drm/" + base_name(node.path) + "/device/driver");
    cards.push_back(std::move(card));
  }
  return cards;
}

}  // namespace facet::probe
