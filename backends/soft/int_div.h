// Floor and ceiling division of signed integers by a positive divisor: the
// rounding every decision about which pixel a sub-pixel position falls in needs
// (C++'s / truncates towards zero, which is wrong for negative coordinates).
#pragma once

#include <cstdint>

namespace facet::soft {

// floor(n / d) and ceil(n / d) for d > 0.
inline std::int64_t floor_div(std::int64_t n, std::int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }
inline std::int64_t ceil_div(std::int64_t n, std::int64_t d) { return n >= 0 ? (n + d - 1) / d : -((-n) / d); }

}  // namespace facet::soft
