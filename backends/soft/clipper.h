// Homogeneous clipping (book 4.2.8, done in clip space rather than view space):
// every triangle and line segment is clipped against the near and far planes, so
// geometry behind the eye never reaches the divide, and against a guard band in x
// and y, so that snapped coordinates of primitives far larger than the screen stay
// in range. Primitives inside the guard band are not clipped in x/y at all: the
// rasterizers' bounds cut them at the viewport, exactly and without new vertices.
#pragma once

#include <cstdint>

#include "backends/soft/raster_types.h"
#include "backends/soft/snap.h"

namespace facet::soft {

constexpr int max_clip_vertices = max_polygon_vertices;  // a triangle gains at most one vertex per plane

// Bits of the planes a vertex lies outside of.
enum ClipPlaneBit : std::uint8_t {
  clip_near = 1,
  clip_far = 2,
  clip_left = 4,
  clip_right = 8,
  clip_bottom = 16,
  clip_top = 32,
  // Not a plane: a coordinate is NaN, infinite or beyond +-max_clip_coordinate
  // (float builds; Q16.16 has no such values). Such a vertex is outside every
  // plane too, and a triangle or segment with one is dropped whole: clipping it
  // would form inf - inf or 0 x inf, and no pixel it could give is meaningful.
  clip_invalid = 64,
};

// 2^60: guard * w and the clipper's differences and interpolations of coordinates
// this large stay finite in float, so that clipping and snapping see no NaN.
inline constexpr float max_clip_coordinate = 1152921504606846976.0f;

// guard: the guard band's half-extent in NDC units (x and y within +-guard * w).
std::uint8_t clip_outcode(const rvec4& p, real guard);

// Clips a triangle (its outcodes given) into a convex polygon, written to out in
// the input's winding order. Returns the vertex count: 0 (nothing left, or a
// vertex is clip_invalid) or 3..9.
int clip_triangle(const ClipVertex* const in[3], const std::uint8_t outcodes[3], real guard,
                  ClipVertex out[max_clip_vertices]);

// Clips the segment a -> b (outcodes given) against the planes an end lies
// outside of, in one parametric pass (Liang-Barsky). Returns false when nothing is
// left or an end is clip_invalid; else out[0], out[1] are the ends in the input's direction. An end inside
// every plane is copied unchanged, so segments of a strip sharing it keep exactly
// the same point.
bool clip_segment(const ClipVertex& a, const ClipVertex& b, const std::uint8_t outcodes[2], real guard,
                  ClipVertex out[2]);

}  // namespace facet::soft
