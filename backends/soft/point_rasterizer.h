// Points, one pixel each: the pixel whose area [16 px, 16 px + 16) x
// [16 py, 16 py + 16) (sub-pixels, 28.4) contains the snapped point. The area
// holds its top and left edges, not its right and bottom ones: a point exactly
// on the edge between two pixels belongs to the one right of it (or below it), a
// point on a corner to the pixel below and right, the tie the line walk uses too
// (line_rasterizer.h). Pixel centres sit at +8, so a point within half a pixel of
// a centre, ties aside, lands in that pixel. Depth is tested and written as for any
// fragment; colour and texcoords are the vertex's own. Culling does not apply.
#pragma once

#include <cstdint>

#include "backends/soft/raster_target.h"
#include "backends/soft/raster_types.h"

namespace facet::soft {

// Draws the point if its pixel lies inside target.bounds. Returns the pixels written (0 or 1).
std::uint64_t rasterize_point(const ScreenVertex& point, const RasterState& state, const RasterTarget& target);

}  // namespace facet::soft
