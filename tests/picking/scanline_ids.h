// What the polygon-id tests share: a software backend in scanline mode that
// keeps the frame's polygon ids, and the pixel-less target it renders to (its
// bands go to a flush that drops them; only the ids are read).
#pragma once

#include <cstdint>

#include "backends/soft/soft_backend.h"
#include "runtime/backend/target.h"

namespace facet::test {

inline void drop_band(const soft::Band&, void*) {}

inline soft::SoftBackendDesc scanline_with_polygon_ids() {
  soft::SoftBackendDesc desc;
  desc.visibility = soft::Visibility::scanline;
  desc.keep_polygon_ids = true;
  desc.flush = drop_band;
  return desc;
}

inline RenderTarget pixelless_target(std::int32_t width, std::int32_t height) {
  RenderTarget target;
  target.color.width = width;
  target.color.height = height;
  target.color.format = PixelFormat::xrgb8888;
  return target;
}

}  // namespace facet::test
