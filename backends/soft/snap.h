// Snapping: the step from facet::real to integers. A clipped polygon's vertices
// are divided by w, mapped to the viewport and rounded to the 28.4 sub-pixel grid;
// depth becomes unsigned 0.32, varyings 16.16, and 1/w a per-polygon weight
// (raster_types.h). Everything after this is integer in every build.
#pragma once

#include "backends/soft/raster_types.h"
#include "runtime/render/target.h"

namespace facet::soft {

constexpr int max_polygon_vertices = 9;  // a triangle clipped by six planes

struct SnapViewport {
  std::int32_t x = 0, y = 0, width = 1, height = 1;  // logical pixels
};

// Perspective weight of a vertex for the polygon it belongs to (see raster_types.h).
struct SnappedVertex {
  ScreenVertex screen;
  std::uint32_t q = 0;  // w_min / w, unsigned 0.16, in [1, 2^16]
};

// Snaps one vertex with w > 0 (clipping against the near plane guarantees it).
ScreenVertex snap_vertex(const ClipVertex& v, const SnapViewport& viewport);

// The perspective weights q_i = w_min / w_i of one polygon's vertices.
void perspective_weights(const real* w, int count, std::uint32_t* q);

// Snaps count (at most max_polygon_vertices) vertices of one clipped polygon.
void snap_polygon(const ClipVertex* in, int count, const SnapViewport& viewport, SnappedVertex* out);

// A colour in [0, 1] as 8-bit channels, rounded to nearest (for flat shading).
Rgba8 snap_color(const rvec4& c);

}  // namespace facet::soft
