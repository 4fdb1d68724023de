// The DRM display's clock: CLOCK_MONOTONIC, the clock of DRM's event
// timestamps (DRM_CAP_TIMESTAMP_MONOTONIC) and of the frame loop's deadlines.
#pragma once

#include <time.h>

#include <cstdint>

namespace facet::drm {

inline std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000000000 + now.tv_nsec;
}

}  // namespace facet::drm
