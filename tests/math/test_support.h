// Support for the math tests: reference arithmetic written independently of
// fixed.h (plain int64 quotient and remainder), a throwing FACET_CHECK handler,
// and printers so that failures show values instead of bytes.
#pragma once

#include <cstdint>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "runtime/core/check.h"
#include "runtime/math/fixed_vec.h"

namespace facet::math::test {

inline std::int64_t clamp_to_int32(std::int64_t v) {
  if (v > std::numeric_limits<std::int32_t>::max()) return std::numeric_limits<std::int32_t>::max();
  if (v < std::numeric_limits<std::int32_t>::min()) return std::numeric_limits<std::int32_t>::min();
  return v;
}

// n / d rounded to nearest, ties away from zero, for d != 0 and |n| < 2^62.
inline std::int64_t divide_nearest(std::int64_t n, std::int64_t d) {
  std::int64_t q = n / d;  // truncated
  const std::int64_t r = n % d;
  const std::int64_t twice_r = r < 0 ? -2 * r : 2 * r;
  const std::int64_t abs_d = d < 0 ? -d : d;
  if (twice_r >= abs_d) q += ((n < 0) != (d < 0)) ? -1 : 1;
  return q;
}

struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void throwing_check_handler(const char*, const char* message, const char*, int) {
  throw CheckFailure(message);
}

// Turns FACET_CHECK failures into CheckFailure exceptions while it lives.
class ScopedThrowingChecks {
 public:
  ScopedThrowingChecks() : previous_(set_check_handler(throwing_check_handler)) {}
  ~ScopedThrowingChecks() { set_check_handler(previous_); }
  ScopedThrowingChecks(const ScopedThrowingChecks&) = delete;
  ScopedThrowingChecks& operator=(const ScopedThrowingChecks&) = delete;

 private:
  CheckHandler previous_;
};

}  // namespace facet::math::test

namespace facet::math {

// Found by GoogleTest through ADL.
template <int F>
void PrintTo(Fixed<F> x, std::ostream* os) {
  *os << to_double(x) << " (raw " << x.raw() << ")";
}
template <int N>
void PrintTo(const FixedVec<N>& v, std::ostream* os) {
  *os << "(";
  for (int i = 0; i < N; ++i) *os << (i ? ", " : "") << to_double(v[i]);
  *os << ")";
}
template <int N>
void PrintTo(const FixedMat<N>& m, std::ostream* os) {
  *os << "columns ";
  for (int c = 0; c < N; ++c) PrintTo(m[c], os);
}

}  // namespace facet::math
