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
  clip_near = 1, clip_far = 2, clip_left = 4, clip_right = 8, clip_bottom = 16, clip_top = 32,
};

// guard: the guard band's half-extent in NDC units (x and y within +-guard * w).
std::uint8_t clip_outcode(const rvec4& p, real guard);

// Clips a triangle (its outcodes given) into a convex polygon, written to out in
// the input's winding order. Returns the vertex count: 0 (nothing left) or 3..9.
int clip_triangle(const ClipVertex* const in[3], const std::uint8_t outcodes[3], real guard,
                  ClipVertex out[max_clip_vertices]);

// Clips the segment a -> b (outcodes given) against the planes an end lies
// outside of, in one parametric pass (Liang-Barsky). Returns false when nothing is
// left; else out[0], out[1] are the ends in the input's direction. An end inside
// every plane is copied unchanged, so segments of a strip sharing it keep exactly
// the same point.
bool clip_segment(const ClipVertex& a, const ClipVertex& b, const std::uint8_t outcodes[2], real guard,
                  ClipVertex out[2]);

}  // namespace facet::soft
