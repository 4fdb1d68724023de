// The specular power x^s of Blinn-Phong (book 4.4, which draws it from a table
// too), in integers so that the vertex stage of the fixed-point build and the
// per-pixel stage of both builds give the same bytes on every CPU:
//   x^s = 2^-(s * -log2 x),
// -log2 from the position of x's top bit and a 1025-entry table of log2(1 + f),
// 2^-y from a shift and a 257-entry table of 2^-f, both linearly interpolated
// (tables computed by the compiler). x is unsigned 0.16 in [0, 1] (n.h), s is
// shininess in 8.8 (1 to 2048), the result 0.16. The tables add under 2e-5 to
// the result; the input's own 2^-17 rounding moves x^s by up to s * 2^-17 near
// x = 1 (1.6% at s = 2048).
#pragma once

#include <cstdint>

namespace facet::soft {

inline constexpr float min_shininess = 1.0f;
inline constexpr float max_shininess = 2048.0f;

// Shininess clamped to [min_shininess, max_shininess] (NaN: the least), in 8.8.
std::uint32_t shininess_8_8(float shininess);

// x^s: x in 0.16 (clamped to [0, 1]), s in 8.8, result in 0.16.
std::int32_t specular_power(std::int32_t x, std::uint32_t shininess);

}  // namespace facet::soft
