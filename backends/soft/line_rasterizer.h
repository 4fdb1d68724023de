// Line segments, one pixel wide (book 4.9.1), by the diamond-exit rule of OpenGL
// and Direct3D (GL 4.6 section 14.5.1), evaluated exactly on the snapped 28.4
// coordinates, in integers:
//   * pixel (c, r) owns the open diamond |X - (16c + 8)| + |Y - (16r + 8)| < 8
//     around its centre (X, Y in sub-pixels);
//   * a segment from S to E draws every pixel whose diamond it crosses, except
//     the one whose diamond contains E. A segment that starts and ends in one
//     diamond draws nothing.
// So a line strip or loop whose shared vertex lies in a diamond draws that pixel
// once, by the segment that starts there: drawn with vertices on pixel centres, a
// closed square writes each corner once. (A shared vertex within half a pixel of
// a pixel corner lies in no diamond; at a sharp turn both segments may then cross
// one diamond near it and draw it twice, as in GL.)
//
// The walk: the major axis is x when |dx| >= |dy|, else y. For a slope of at most
// 1, the diamonds a segment crosses are one per column (row, for y-major): in
// column c, the one whose row holds the segment's y at the column's centre line
// X = 16c + 8. So the walk visits the columns whose centre line lies between the
// ends, half-open in the direction of travel (S.x <= X < E.x going right,
// E.x < X <= S.x going left), plus the column behind S when S lies in a diamond
// there, and leaves out the pixel whose diamond holds E. Its row, floor(y / 16),
// follows an integer DDA with an error term (book 4.9.1, listing 4.16), exact
// rationals throughout. The ends are never swapped (listing 4.17 swaps them):
// the rule is not symmetric.
//
// Ties: a segment passing exactly through the corner two diamonds share on a
// centre line (y = 16r there) crosses neither; GL perturbs such lines by a tiny
// amount, here fixed as +y for x-major and +x for y-major segments: the pixel
// below (right of) the corner is drawn, the one whose half-open span [16r, 16r+16)
// holds the crossing, the same tie as points (point_rasterizer.h).
//
// Per pixel, t = (X - S.x) / (E.x - S.x) along the major axis (clamped to 0 for
// the column behind S); depth is linear in t (z/w is linear on the screen),
// varyings perspective-correct with the ends' weights q (raster_types.h).
// Only pixels inside target.bounds are visited. Faces and culling do not apply.
#pragma once

#include <cstdint>

#include "backends/soft/raster_target.h"
#include "backends/soft/snap.h"

namespace facet::soft {

// Draws the segment from `from` to `to`. Returns the number of pixels written.
std::uint64_t rasterize_line(const SnappedVertex& from, const SnappedVertex& to, const RasterState& state,
                             const RasterTarget& target);

}  // namespace facet::soft
