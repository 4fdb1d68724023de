// Triangle setup in integer arithmetic (book 4.2.5's scanline fill, made exact):
// edge functions over the 28.4 sub-pixel grid, the winding for face culling, the
// top-left fill rule, and the reciprocal of the area that turns edge functions
// into barycentric weights.
//
// Conventions (docs/CONTRIBUTING.md): image coordinates, x right, y down. A triangle
// that is counter-clockwise in NDC (y up; front-facing, as in glTF and GL) is
// clockwise in image coordinates: its signed area (x1-x0)(y2-y0)-(x2-x0)(y1-y0)
// is negative. Setup reorders every triangle it keeps to a positive area, so edge
// functions are positive inside. A pixel centre exactly on an edge belongs to the
// triangle only if the edge is a top edge (horizontal, the triangle below it) or a
// left edge (the Direct3D 10 rule), so triangles sharing an edge cover each pixel
// exactly once.
#pragma once

#include <cstdint>

#include "backends/soft/snap.h"
#include "runtime/backend/backend.h"

namespace facet::soft {

// E(X, Y) = a X + b Y + c over sub-pixel coordinates; |E| < 2^40 in range.
struct EdgeFunction {
  std::int64_t a = 0, b = 0, c = 0;
  bool top_left = false;
  std::int64_t at(std::int64_t x, std::int64_t y) const { return a * x + b * y + c; }
};

// Barycentric weights are unsigned 0.28 fixed point.
constexpr int barycentric_bits = 28;

struct TriangleSetup {
  SnappedVertex v[3];    // reordered to a positive area
  EdgeFunction edge[3];  // edge[i] is opposite v[i]: zero on it, area2 at v[i]
  std::int64_t area2 = 0;
  std::uint64_t inv_area = 0;                               // 2^(28 + 32) / area2, so b_i = (E_i * inv_area) >> 32
  std::int32_t min_x = 0, max_x = 0, min_y = 0, max_y = 0;  // covered pixel bounds (inclusive), unclipped
  bool front_facing = true;  // counter-clockwise in NDC, as drawn (before any mirror swap of the cull side)
  std::uint32_t id = 0;      // scanline mode's polygon id, set by the caller (setup leaves it)
};

// Sets up v0 v1 v2. Returns false when the triangle is degenerate (zero area),
// culled, or covers no pixel centre.
bool setup_triangle(const SnappedVertex& v0, const SnappedVertex& v1, const SnappedVertex& v2, CullMode cull,
                    TriangleSetup& out);

// The same for the vertices already in t.v, set up in place (v[1] and v[2]
// exchanged where the area is negative): a caller that snaps straight into t
// copies no vertex.
bool setup_triangle(CullMode cull, TriangleSetup& t);

}  // namespace facet::soft
