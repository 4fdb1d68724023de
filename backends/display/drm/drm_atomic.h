// The DRM display's atomic present path: where the card accepts
// DRM_CLIENT_CAP_ATOMIC, the open's modeset is one atomic commit (the
// connector on the CRTC, the CRTC active with a mode blob, the primary plane
// over the whole mode) and each frame is a nonblocking atomic commit of the
// primary plane's FB_ID with DRM_MODE_PAGE_FLIP_EVENT, whose event libdrm
// hands to the same page_flip_handler as a legacy flip's. The property ids are
// looked up once at open; the modeset goes through one libdrm request, and
// each flip straight to DRM_IOCTL_MODE_ATOMIC with its one property in arrays
// on the stack, so a frame allocates nothing.
#pragma once

#include <xf86drmMode.h>

#include <cstdint>
#include <memory>
#include <string>

#include "backends/display/drm/drm_atomic_properties.h"
#include "runtime/core/error.h"

namespace facet::drm {

class AtomicOutput {
 public:
  // Switches the fd to atomic (DRM_CLIENT_CAP_ATOMIC) and looks up the
  // objects' properties: unsupported where the card refuses the cap or an
  // object lacks a property, naming `path` and the reason.
  static Result<std::unique_ptr<AtomicOutput>> create(int fd, const std::string& path, const AtomicObjects& objects);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();

  // The open's modeset, blocking (DRM_MODE_ATOMIC_ALLOW_MODESET): the mode
  // is shown from `framebuffer` when this returns.
  Status modeset(const drmModeModeInfo& mode, std::uint32_t framebuffer);

  // Queues a flip to `framebuffer` at the next vblank, DRM_MODE_ATOMIC_NONBLOCK
  // | DRM_MODE_PAGE_FLIP_EVENT, `user` the event's user data. EBUSY while a
  // commit is still queued, as for a legacy page flip.
  Status flip(std::uint32_t framebuffer, void* user);

  // DPMS the atomic way: the CRTC's ACTIVE, its mode and planes kept; a
  // blocking commit with DRM_MODE_ATOMIC_ALLOW_MODESET. While inactive, a
  // flip with an event is refused (EINVAL, drm_atomic_crtc_check).
  Status set_active(bool active);

 private:
  AtomicOutput(int fd, std::string path, const AtomicObjects& objects, const AtomicPropertyIds& ids,
               drmModeAtomicReq* request)
      : fd_(fd), path_(std::move(path)), objects_(objects), ids_(ids), request_(request) {}
  Status commit(std::uint32_t flags, void* user, const char* what);

  int fd_;
  std::string path_;
  AtomicObjects objects_;
  AtomicPropertyIds ids_;
  drmModeAtomicReq* request_;
  std::uint32_t mode_blob_ = 0;  // the modeset's MODE_ID blob, destroyed on close
};

}  // namespace facet::drm
