// The level of detail of a textured triangle (GL ES 2.0 3.7.7's lambda =
// log2(rho), rho the texels a pixel step covers), chosen once per triangle: rho^2
// is the triangle's area in texels over its area in pixels, both from values
// setup already has (the snapped vertices' texcoords and the edge functions'
// doubled area), so it costs three integer log2s a triangle and nothing a pixel.
//
// What per-triangle costs against GL's per-pixel choice from derivatives:
// - a triangle seen at a slant takes one level throughout, where GL would step
//   to coarser levels towards the far end (perspective within a triangle);
// - rho is the geometric mean of the two axes' scales (sqrt of the area ratio),
//   where GL takes the larger: an anisotropic footprint picks a finer level than
//   GL does, sharper and a little more aliased.
// Both vanish for a triangle drawn square-on at a uniform scale; the per-pixel
// choice can replace this once the span loop steps texcoord derivatives.
//
// Lines and points have no area: they sample level 0 with the magnification
// filter (lambda 0). Integer arithmetic only (a per-triangle, integer-only file).
#pragma once

#include <cstdint>

#include "backends/soft/soft_texture.h"
#include "backends/soft/triangle_setup.h"

namespace facet::soft {

// log2(x) for x > 0, 16.16 fixed point, the fraction truncated: exact for powers
// of two. The fraction comes bit by bit from squaring the mantissa (no table).
std::int32_t log2_q16(std::uint64_t x);

// lambda of the triangle for texture t, 8.8 fixed point (texture_sampler.h's
// lod_frac_bits), floored; a very negative value when the triangle's texcoords
// cover no area (magnification).
std::int32_t triangle_lod(const SoftTexture& t, const TriangleSetup& tri);

}  // namespace facet::soft
