// The KMS framebuffer of a GBM buffer object, made once per buffer object and
// kept with it: gbm_bo_set_user_data holds the framebuffer id, and its destroy
// callback (gbm.h: called when the object is destroyed, with the surface)
// removes the framebuffer (drmModeRmFB). A gbm_surface hands out the same few
// buffer objects frame after frame, so after the first frames no framebuffer
// is added again.
#pragma once

#include <gbm.h>

#include <cstdint>

#include "runtime/core/error.h"

namespace facet::gbm {

// Counts framebuffers made and removed: for tests and --stats.
struct FramebufferCounts {
  std::uint64_t added = 0;
  std::uint64_t removed = 0;
};

// The framebuffer id of `bo` on the card `fd`: the cached one, else one made
// now with drmModeAddFB2 (the object's format, size, pitch and handle) and
// cached. device_unavailable naming the call and errno where the kernel
// refuses it. `counts` must outlive the buffer object.
Result<std::uint32_t> framebuffer_of(int fd, gbm_bo* bo, FramebufferCounts& counts);

}  // namespace facet::gbm
