// Helpers for the rasterizer tests: place triangles at exact sub-pixel positions
// through the whole pipeline (identity camera, power-of-two viewport, so NDC maps
// to the 28.4 grid without rounding), and an independent reference for coverage.
#pragma once

#include <cstdint>
#include <vector>

#include "backends/soft/soft_backend.h"

namespace facet::test {

// A point on the 1/16-pixel grid, image coordinates (y down).
struct SubPixel {
  std::int64_t x, y;
};

struct Canvas {
  std::int32_t width, height;
  std::vector<std::uint32_t> pixels;  // XRGB8888
  std::uint32_t at(std::int32_t x, std::int32_t y) const { return pixels[std::size_t(y) * width + x]; }
};

// NDC of a sub-pixel position in a width x height viewport (exact for powers of two).
float ndc_x(std::int64_t sub_x, std::int32_t width);
float ndc_y(std::int64_t sub_y, std::int32_t height);

// Draws each triangle (3 points each) unlit, flat, with the given colours
// (one per triangle, 0xRRGGBB), depth test off, culling off, into a black canvas.
struct FlatTriangle {
  SubPixel v[3];
  std::uint32_t rgb = 0xFFFFFF;
};
Canvas draw_flat(const std::vector<FlatTriangle>& triangles, std::int32_t width, std::int32_t height,
                 BackendStats* stats = nullptr, CullMode cull = CullMode::none);

// Reference coverage of pixel (px, py): exact edge functions at the pixel centre
// in rational form, with the top-left rule, written independently of the backend.
bool reference_covers(const SubPixel v[3], std::int32_t px, std::int32_t py);

}  // namespace facet::test
