// Range reduction to [-pi/4, pi/4] and Taylor polynomials (see trig.h).
#include "runtime/math/trig.h"

#include <cmath>
#include <cstdint>

namespace facet::math {
namespace {

// pi/2 = half_pi_1 + half_pi_2 + half_pi_3 (+ 5.4e-15). The first two have 8
// significant bits, so k * half_pi_1 and k * half_pi_2 are exact for |k| < 2^16
// and subtracting them loses nothing (Cody and Waite's reduction). Larger
// arguments take the same steps in double, with a 28-bit first part.
constexpr float half_pi_1 = 0x1.92p+0f;
constexpr float half_pi_2 = 0x1.fcp-12f;
constexpr float half_pi_3 = -0x1.5777a6p-21f;
constexpr float two_over_pi = 0x1.45f306p-1f;
constexpr double half_pi_1_wide = 0x1.921fb54p+0;
constexpr double half_pi_2_wide = 0x1.10b4611a62633p-30;
constexpr double two_over_pi_wide = 0x1.45f306dc9c883p-1;
constexpr float largest_single_reduction = 65536.0f;
constexpr float largest_reducible = 16777216.0f;  // 2^24

struct Reduced {
  float r;                 // in about [-pi/4, pi/4]
  std::uint32_t quadrant;  // x = r + quadrant * pi/2 (mod 2 pi)
};

// The nearest integer to t, for |t| < 2^30. Any integer near t would do: r lands
// a little past pi/4 at worst, where the polynomials are still accurate.
template <class Real>
std::int32_t nearest_int(Real t) {
  return static_cast<std::int32_t>(t < Real{0} ? t - Real{0.5} : t + Real{0.5});
}

Reduced reduce(float x) {
  if (x <= largest_single_reduction && x >= -largest_single_reduction) {
    const std::int32_t k = nearest_int(x * two_over_pi);
    const auto kf = static_cast<float>(k);
    return {((x - kf * half_pi_1) - kf * half_pi_2) - kf * half_pi_3, static_cast<std::uint32_t>(k) & 3u};
  }
  const double wide = x;
  const std::int32_t k = nearest_int(wide * two_over_pi_wide);
  const auto kd = static_cast<double>(k);
  const double r = (wide - kd * half_pi_1_wide) - kd * half_pi_2_wide;
  return {static_cast<float>(r), static_cast<std::uint32_t>(k) & 3u};
}

// Taylor series to r^9 and r^10: on |r| <= pi/4 the first omitted terms are
// below 2e-9, far under a float ulp of the result.
float sin_poly(float r) {
  const float z = r * r;
  return r + r * z * (-1.0f / 6.0f + z * (1.0f / 120.0f + z * (-1.0f / 5040.0f + z * (1.0f / 362880.0f))));
}

float cos_poly(float r) {
  const float z = r * r;
  const float tail = 1.0f / 24.0f + z * (-1.0f / 720.0f + z * (1.0f / 40320.0f + z * (-1.0f / 3628800.0f)));
  return 1.0f - 0.5f * z + z * z * tail;
}

bool reducible(float x) { return x <= largest_reducible && x >= -largest_reducible; }  // false for NaN

constexpr float not_a_number = __builtin_nanf("");

// asin(y) for |y| <= 1/2: its Taylor series to y^19 in double (each term
// (2n)! / (4^n (n!)^2 (2n+1)) y^(2n+1)); the first left out is below 4e-9.
double asin_series(double y) {
  const double z = y * y;
  double sum = 0.0;
  double coefficient = 1.0;  // (2n)! / (4^n (n!)^2)
  double power = y;
  for (int n = 0; n <= 9; ++n) {
    sum += coefficient * power / double(2 * n + 1);
    coefficient *= double(2 * n + 1) / double(2 * n + 2);
    power *= z;
  }
  return sum;
}

constexpr double pi_wide = 3.141592653589793;

}  // namespace

float acos(float x) {
  if (!(x >= -1.0f && x <= 1.0f)) return not_a_number;
  const double d = x;
  // acos(x) = pi/2 - asin(x) near 0; 2 asin(sqrt((1 - x) / 2)) towards 1, which
  // keeps the series' argument at or below 1/2 (sqrt is correctly rounded everywhere).
  if (d <= 0.5 && d >= -0.5) return float(pi_wide / 2 - asin_series(d));
  if (d > 0.5) return float(2.0 * asin_series(std::sqrt((1.0 - d) / 2.0)));
  return float(pi_wide - 2.0 * asin_series(std::sqrt((1.0 + d) / 2.0)));
}

float sin(float x) {
  if (!reducible(x)) return not_a_number;
  const Reduced a = reduce(x);
  switch (a.quadrant) {
    case 0: return sin_poly(a.r);
    case 1: return cos_poly(a.r);
    case 2: return -sin_poly(a.r);
    default: return -cos_poly(a.r);
  }
}

float cos(float x) {
  if (!reducible(x)) return not_a_number;
  const Reduced a = reduce(x);
  switch (a.quadrant) {
    case 0: return cos_poly(a.r);
    case 1: return -sin_poly(a.r);
    case 2: return -cos_poly(a.r);
    default: return sin_poly(a.r);
  }
}

float tan(float x) {
  if (!reducible(x)) return not_a_number;
  const Reduced a = reduce(x);
  const float s = sin_poly(a.r);
  const float c = cos_poly(a.r);
  // tan(r + pi/2) = -cos(r) / sin(r); at r == 0 that divides by zero and gives
  // -inf, but no float x reduces to exactly r == 0 in an odd quadrant.
  return (a.quadrant & 1u) == 0 ? s / c : -c / s;
}

}  // namespace facet::math
