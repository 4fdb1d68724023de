// The DRM display's atomic present path (drm_atomic.h).
#include "backends/display/drm/drm_atomic.h"

#include <xf86drm.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace facet::drm {

namespace {

Result<AtomicPropertyTables> read_tables(int fd, const AtomicObjects& objects) {
  Result<std::vector<NamedProperty>> connector =
      read_object_properties(fd, objects.connector, DRM_MODE_OBJECT_CONNECTOR);
  if (!connector) return connector.error();
  Result<std::vector<NamedProperty>> crtc = read_object_properties(fd, objects.crtc, DRM_MODE_OBJECT_CRTC);
  if (!crtc) return crtc.error();
  Result<std::vector<NamedProperty>> plane = read_object_properties(fd, objects.plane, DRM_MODE_OBJECT_PLANE);
  if (!plane) return plane.error();
  return AtomicPropertyTables{std::move(*connector), std::move(*crtc), std::move(*plane)};
}

}  // namespace

Result<std::unique_ptr<AtomicOutput>> AtomicOutput::create(int fd, const std::string& path,
                                                           const AtomicObjects& objects) {
  if (drmSetClientCap(fd, DRM_CLIENT_CAP_ATOMIC, 1) != 0) {
    return make_error(ErrorCode::unsupported, path + ": DRM_CLIENT_CAP_ATOMIC refused: " + std::strerror(errno));
  }
  Result<AtomicPropertyTables> tables = read_tables(fd, objects);
  if (!tables) return make_error(tables.code(), path + ": " + tables.error().message);
  Result<AtomicPropertyIds> ids = find_atomic_property_ids(*tables);
  if (!ids) return make_error(ids.code(), path + ": " + ids.error().message);
  drmModeAtomicReq* request = drmModeAtomicAlloc();
  if (request == nullptr) return make_error(ErrorCode::out_of_memory, path + ": drmModeAtomicAlloc failed");
  return std::unique_ptr<AtomicOutput>(new AtomicOutput(fd, path, objects, *ids, request));
}

AtomicOutput::~AtomicOutput() {
  drmModeAtomicFree(request_);
  if (mode_blob_ != 0) drmModeDestroyPropertyBlob(fd_, mode_blob_);
}

Status AtomicOutput::commit(std::uint32_t flags, void* user, const char* what) {
  if (drmModeAtomicCommit(fd_, request_, flags, user) != 0) {
    return make_error(ErrorCode::device_unavailable, path_ + ": drmModeAtomicCommit (" + what + ") on CRTC " +
                                                         std::to_string(objects_.crtc) + ": " + std::strerror(errno));
  }
  return Status::success();
}

Status AtomicOutput::modeset(const drmModeModeInfo& mode, std::uint32_t framebuffer) {
  if (mode_blob_ != 0) drmModeDestroyPropertyBlob(fd_, std::exchange(mode_blob_, 0));
  if (drmModeCreatePropertyBlob(fd_, &mode, sizeof mode, &mode_blob_) != 0) {
    return make_error(ErrorCode::device_unavailable,
                      path_ + ": drmModeCreatePropertyBlob of the mode: " + std::strerror(errno));
  }
  drmModeAtomicSetCursor(request_, 0);
  for (const AtomicItem& item : modeset_items(ids_, objects_, mode_blob_, mode, framebuffer)) {
    if (drmModeAtomicAddProperty(request_, item.object, item.property, item.value) < 0) {
      return make_error(ErrorCode::out_of_memory, path_ + ": drmModeAtomicAddProperty failed");
    }
  }
  return commit(DRM_MODE_ATOMIC_ALLOW_MODESET, nullptr, "modeset");
}

Status AtomicOutput::set_active(bool active) {
  drmModeAtomicSetCursor(request_, 0);
  if (drmModeAtomicAddProperty(request_, objects_.crtc, ids_.crtc.active, active ? 1 : 0) < 0) {
    return make_error(ErrorCode::out_of_memory, path_ + ": drmModeAtomicAddProperty failed");
  }
  return commit(DRM_MODE_ATOMIC_ALLOW_MODESET, nullptr, active ? "ACTIVE 1" : "ACTIVE 0");
}

// libdrm's drmModeAtomicCommit copies and sorts the request into arrays it
// mallocs on every call. A flip is one object and one property, so it goes
// straight to DRM_IOCTL_MODE_ATOMIC (struct drm_mode_atomic, drm_mode.h) with
// arrays on the stack: a frame allocates nothing.
Status AtomicOutput::flip(std::uint32_t framebuffer, void* user) {
  const AtomicItem item = flip_item(ids_, objects_, framebuffer);
  std::uint32_t objects[1] = {item.object};
  std::uint32_t property_counts[1] = {1};
  std::uint32_t properties[1] = {item.property};
  std::uint64_t values[1] = {item.value};
  drm_mode_atomic atomic{};
  atomic.flags = DRM_MODE_ATOMIC_NONBLOCK | DRM_MODE_PAGE_FLIP_EVENT;
  atomic.count_objs = 1;
  atomic.objs_ptr = reinterpret_cast<std::uintptr_t>(objects);
  atomic.count_props_ptr = reinterpret_cast<std::uintptr_t>(property_counts);
  atomic.props_ptr = reinterpret_cast<std::uintptr_t>(properties);
  atomic.prop_values_ptr = reinterpret_cast<std::uintptr_t>(values);
  atomic.user_data = reinterpret_cast<std::uintptr_t>(user);
  if (drmIoctl(fd_, DRM_IOCTL_MODE_ATOMIC, &atomic) != 0) {
    return make_error(ErrorCode::device_unavailable, path_ + ": DRM_IOCTL_MODE_ATOMIC (page flip) on CRTC " +
                                                         std::to_string(objects_.crtc) + ": " + std::strerror(errno));
  }
  return Status::success();
}

}  // namespace facet::drm
