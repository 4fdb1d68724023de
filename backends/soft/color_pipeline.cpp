#include "backends/soft/color_pipeline.h"

namespace facet::soft {
namespace {

// ln(x) for x > 0 and exp(x), good to ~1e-15 relative, as constant expressions.
constexpr double ln(double x) {
  int k = 0;
  while (x > 2.0) x /= 2.0, ++k;
  while (x < 1.0) x *= 2.0, --k;
  const double y = (x - 1.0) / (x + 1.0);  // ln x = 2 atanh y, |y| <= 1/3
  double term = y, sum = 0.0;
  for (int n = 1; n < 80; n += 2, term *= y * y) sum += term / n;
  return 2.0 * sum + k * 0.69314718055994530942;
}
constexpr double exp(double x) {
  int halvings = 0;
  while (x > 0.5 || x < -0.5) x /= 2.0, ++halvings;
  double term = 1.0, sum = 1.0;
  for (int n = 1; n < 30; ++n) term *= x / n, sum += term;
  while (halvings-- > 0) sum *= sum;
  return sum;
}
constexpr double pow(double x, double e) { return x <= 0.0 ? 0.0 : exp(e * ln(x)); }

constexpr double srgb_to_linear(double s) { return s <= 0.04045 ? s / 12.92 : pow((s + 0.055) / 1.055, 2.4); }
constexpr double linear_to_srgb(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * pow(l, 1.0 / 2.4) - 0.055; }
constexpr std::int32_t round_half_up(double v) { return std::int32_t(v + 0.5); }

}  // namespace

// The tables are built by the compiler, once, from the exact transfer functions.
constexpr std::array<std::uint8_t, linear_one + 1> srgb_encode_table = [] {
  std::array<std::uint8_t, linear_one + 1> t{};
  for (std::int32_t i = 0; i <= linear_one; ++i)
    t[i] = std::uint8_t(round_half_up(linear_to_srgb(double(i) / linear_one) * 255.0));
  return t;
}();

// sRGB 8-bit -> linear 0.16, and the identity 8-bit -> 0.16 for linear textures.
constexpr std::array<std::uint32_t, 256> srgb_decode_table = [] {
  std::array<std::uint32_t, 256> t{};
  for (int i = 0; i < 256; ++i) t[i] = std::uint32_t(round_half_up(srgb_to_linear(i / 255.0) * decoded_one));
  return t;
}();
constexpr std::array<std::uint32_t, 256> linear_decode_table = [] {
  std::array<std::uint32_t, 256> t{};
  for (int i = 0; i < 256; ++i) t[i] = std::uint32_t(round_half_up(i * double(decoded_one) / 255.0));
  return t;
}();

}  // namespace facet::soft
