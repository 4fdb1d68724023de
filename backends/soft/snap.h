// Snapping: the step from facet::real to integers. A clipped polygon's vertices
// are divided by w, mapped to the viewport and rounded to the 28.4 sub-pixel grid;
// depth becomes unsigned 0.32, varyings 16.16, and 1/w a per-polygon weight
// (raster_types.h). Everything after this is integer in every build.
#pragma once

#include "backends/soft/color_pipeline.h"
#include "backends/soft/raster_types.h"
#include "runtime/backend/target.h"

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
// Only varyings [0, varyings) are snapped, the rest left 0: a draw whose
// fragments read none of the later ones (raster_types.h's order) skips them.
ScreenVertex snap_vertex(const ClipVertex& v, const SnapViewport& viewport, int varyings = max_varyings);

// snap_vertex(v, viewport).y alone (one division, not three): which rows a
// vertex lies on, for a band to find the triangles that reach it.
std::int32_t snap_row(const ClipVertex& v, const SnapViewport& viewport);

// Snaps varyings [first, last) of v into s.
void snap_varyings(const ClipVertex& v, int first, int last, ScreenVertex& s);
// Snaps colour c into s's colour varyings (varying_r .. varying_a) as snap_vertex
// snaps a vertex's: e.g. a two-sided draw's back colour into a copy of the front
// side's snapped vertex, with no copy of the vertex to carry it.
void snap_colors(const rvec4& c, ScreenVertex& s);

// Sets s.unclamped from its depth and colour (raster_types.h's UnclampedBits);
// the snapping functions above call it, as must a caller that writes z or the
// colour varyings of a vertex itself.
void mark_unclamped(ScreenVertex& s);

// Sets the perspective weights q_i = w_min / w_i of one polygon's count
// vertices, whose clip-space w are w[0 .. count).
void perspective_weights(const real* w, int count, SnappedVertex* out);

// Snaps count (at most max_polygon_vertices) vertices of one clipped polygon.
void snap_polygon(const ClipVertex* in, int count, const SnapViewport& viewport, SnappedVertex* out);

// A linear colour in [0, 1] as linear 8.4 rgb and 8-bit alpha, rounded to
// nearest (flat shading: color_pipeline.h encodes it).
LinearColor snap_color(const rvec4& c);

}  // namespace facet::soft
