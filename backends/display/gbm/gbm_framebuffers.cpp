#include "backends/display/gbm/gbm_framebuffers.h"

#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace facet::gbm {
namespace {

// What a buffer object's user data holds: its framebuffer, and where to say
// it was removed.
struct CachedFramebuffer {
  int fd = -1;
  std::uint32_t id = 0;
  FramebufferCounts* counts = nullptr;
};

void remove_framebuffer(gbm_bo* /*bo*/, void* data) {
  auto* cached = static_cast<CachedFramebuffer*>(data);
  drmModeRmFB(cached->fd, cached->id);
  ++cached->counts->removed;
  delete cached;
}

}  // namespace

Result<std::uint32_t> framebuffer_of(int fd, gbm_bo* bo, FramebufferCounts& counts) {
  if (const auto* cached = static_cast<const CachedFramebuffer*>(gbm_bo_get_user_data(bo))) return cached->id;
  const std::uint32_t width = gbm_bo_get_width(bo), height = gbm_bo_get_height(bo);
  const std::uint32_t handles[4] = {gbm_bo_get_handle(bo).u32, 0, 0, 0};
  const std::uint32_t pitches[4] = {gbm_bo_get_stride(bo), 0, 0, 0};
  const std::uint32_t offsets[4] = {0, 0, 0, 0};
  std::uint32_t id = 0;
  if (drmModeAddFB2(fd, width, height, gbm_bo_get_format(bo), handles, pitches, offsets, &id, 0) != 0)
    return make_error(ErrorCode::device_unavailable, "drmModeAddFB2 of a " + std::to_string(width) + "x" +
                                                         std::to_string(height) +
                                                         " GBM buffer: " + std::strerror(errno));
  gbm_bo_set_user_data(bo, new CachedFramebuffer{fd, id, &counts}, remove_framebuffer);
  ++counts.added;
  return id;
}

}  // namespace facet::gbm
