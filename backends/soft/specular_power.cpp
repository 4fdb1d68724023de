#include "backends/soft/specular_power.h"

#include <array>
#include <bit>

namespace facet::soft {
namespace {

// log2 in 1024 steps: its error, times a shininess of up to 2048, is the power's
// relative error (6e-5 at 2048); 2^-f needs only 256.
constexpr int log_table_bits = 10;
constexpr int exp_table_bits = 8;
template <int Bits>
using Table = std::array<std::int32_t, (1 << Bits) + 1>;
constexpr int log_frac_bits = 24;  // log2 table and y = s * -log2 x: 8.24
constexpr int exp_frac_bits = 30;  // 2^-f table: 2.30

// ln m for m in [1, 2], from ln m = 2 atanh((m - 1) / (m + 1)): z <= 1/3, so 40
// terms are exact to double precision. Evaluated by the compiler only.
constexpr double ln(double m) {
  const double z = (m - 1) / (m + 1);
  double term = z, sum = 0;
  for (int k = 0; k < 40; ++k, term *= z * z) sum += term / (2 * k + 1);
  return 2 * sum;
}

// e^-t for t in [0, 1], by its Taylor series.
constexpr double exp_neg(double t) {
  double term = 1, sum = 1;
  for (int k = 1; k < 30; ++k) sum += (term *= -t / k);
  return sum;
}

constexpr double ln2 = 0.693147180559945309417;

constexpr std::int64_t rounded(double v) { return std::int64_t(v + 0.5); }

// log2(1 + i / 1024) in 8.24.
constexpr Table<log_table_bits> log2_table = [] {
  Table<log_table_bits> t{};
  for (std::size_t i = 0; i < t.size(); ++i)
    t[i] = std::int32_t(rounded(ln(1.0 + double(i) / (1 << log_table_bits)) / ln2 * (1 << log_frac_bits)));
  return t;
}();

// 2^(-i / 256) in 2.30.
constexpr Table<exp_table_bits> exp2_table = [] {
  Table<exp_table_bits> t{};
  for (std::size_t i = 0; i < t.size(); ++i)
    t[i] = std::int32_t(rounded(exp_neg(ln2 * double(i) / (1 << exp_table_bits)) * (1 << exp_frac_bits)));
  return t;
}();

// Table value at index i plus the fraction frac / 2^frac_bits of the next step.
template <std::size_t N>
std::int64_t interpolate(const std::array<std::int32_t, N>& t, std::uint32_t i, std::int64_t frac, int frac_bits) {
  const std::int64_t a = t[i], b = t[i + 1];
  return a + (((b - a) * frac) >> frac_bits);
}

// -log2(x / 2^16) in 8.24, for x in [1, 2^16].
std::int64_t negative_log2(std::uint32_t x) {
  const int top = int(std::bit_width(x)) - 1;  // 0..16
  const std::uint32_t m = x << (16 - top);     // [2^16, 2^17): 1 + f in 1.16
  const std::uint32_t f = m - (1u << 16);
  constexpr int frac_bits = 16 - log_table_bits;
  const std::int64_t log_m = interpolate(log2_table, f >> frac_bits, f & ((1u << frac_bits) - 1), frac_bits);
  return (std::int64_t(16 - top) << log_frac_bits) - log_m;
}

// 2^(-y) in 0.16 for y >= 0 in 8.24.
std::int32_t exp2_negative(std::int64_t y) {
  const std::int64_t whole = y >> log_frac_bits;
  if (whole > 16) return 0;
  const std::int64_t f = y & ((std::int64_t(1) << log_frac_bits) - 1);
  constexpr int frac_bits = log_frac_bits - exp_table_bits;
  const std::int64_t e = interpolate(exp2_table, std::uint32_t(f >> frac_bits), f & ((1 << frac_bits) - 1), frac_bits);
  const int shift = exp_frac_bits - 16 + int(whole);
  return std::int32_t((e + (std::int64_t(1) << (shift - 1))) >> shift);
}

}  // namespace

std::uint32_t shininess_8_8(float shininess) {
  if (!(shininess > min_shininess)) return std::uint32_t(min_shininess) << 8;
  if (shininess > max_shininess) return std::uint32_t(max_shininess) << 8;
  return std::uint32_t(shininess * 256.0f + 0.5f);
}

std::int32_t specular_power(std::int32_t x, std::uint32_t shininess) {
  if (x <= 0) return 0;
  if (x >= (1 << 16)) return 1 << 16;
  const std::int64_t y = (negative_log2(std::uint32_t(x)) * std::int64_t(shininess)) >> 8;
  return exp2_negative(y);
}

}  // namespace facet::soft
