// The per-pixel stage (book 4.2.4-4.2.5: scanline fill with a Z-buffer, 4.4.1
// Gouraud interpolation): walks a set-up triangle row by row, finds each row's
// span exactly from the edge functions, tests and writes depth, interpolates the
// varyings with perspective correction (via the per-vertex weights q = w_min/w),
// and encodes colour into the target. Integer arithmetic only.
#pragma once

#include <cstdint>

#include "backends/soft/raster_target.h"
#include "backends/soft/triangle_setup.h"

namespace facet::soft {

// Returns the number of pixels written.
std::uint64_t rasterize_triangle(const TriangleSetup& tri, const RasterState& state, const RasterTarget& target);

}  // namespace facet::soft
