// facet's own float sin, cos and tan for per-object setup (camera projections,
// rotation matrices), written with + - * / only so that every CPU computes the
// same bits: libm's versions differ between C libraries, and nothing that feeds
// a pixel may depend on them. Compiled with -ffp-contract=off, so no fused
// multiply-add changes a rounding.
//
// Accuracy (tested against double) for |x| <= 2^24 rad: sin and cos are within
// 1.2e-7 of the exact value (about 2 ulps near 1), and tan within
// 1.5e-7 * (1 + tan(x)^2), its conditioning near the poles. Past 2^24 rad, where
// floats are 2 rad apart and no longer name an angle, and for NaN or infinity,
// the result is NaN: wrap growing angles (animation time * speed) into a turn.
#pragma once

namespace facet::math {

float sin(float x);
float cos(float x);
float tan(float x);
// acos for x in [-1, 1], within 1e-7 rad of the exact value (a series in double
// and sqrt, which IEEE rounds correctly on every CPU); NaN outside.
float acos(float x);

}  // namespace facet::math
