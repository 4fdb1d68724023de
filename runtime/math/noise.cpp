#include "runtime/math/noise.h"

#include <numeric>

#include "runtime/core/check.h"
#include "runtime/core/random.h"

namespace facet {
namespace {

struct Gradient {
  std::int8_t x, y, z;
};

// Book 4.7.2: the 12 directions from a cube's centre to its edge midpoints, then
// (1,1,0), (-1,1,0), (0,-1,1), (0,-1,-1) again, so the low 4 bits of a hash pick
// one. Every component is -1, 0 or 1: the dot products need no real multiply.
constexpr std::array<Gradient, 16> gradients = {{
    {1, 1, 0},
    {-1, 1, 0},
    {1, -1, 0},
    {-1, -1, 0},
    {1, 0, 1},
    {-1, 0, 1},
    {1, 0, -1},
    {-1, 0, -1},
    {0, 1, 1},
    {0, -1, 1},
    {0, 1, -1},
    {0, -1, -1},
    {1, 1, 0},
    {-1, 1, 0},
    {0, -1, 1},
    {0, -1, -1},
}};

// A lattice index reduced to the table: mod period first (period 0: none), so
// a tileable noise repeats every `period` cells, then mod 256 for the table.
std::uint32_t lattice_index(std::int64_t i, std::int64_t period) {
  if (period > 0) {
    i %= period;
    if (i < 0) i += period;
  }
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(i) & 255u);
}

// Perlin's quintic fade f(t) = 6t^5 - 15t^4 + 10t^3 (book 4.7.6) for t in
// [0, 1] in Q16.16, as t^3 (t (6t - 15) + 10); f(0) = 0 and f(1) = 1 exactly.
std::int64_t fade(std::int64_t t) {
  const std::int64_t inner = ((t * (6 * t - 15 * std::int64_t{noise_one})) >> noise_frac_bits) + 10 * noise_one;
  const std::int64_t t3 = (((t * t) >> noise_frac_bits) * t) >> noise_frac_bits;
  return (t3 * inner) >> noise_frac_bits;
}

// The corrected linInt (BOOK-MAP section 5): a at w = 0, b at w = 1.
std::int64_t lerp(std::int64_t w, std::int64_t a, std::int64_t b) { return a + ((w * (b - a)) >> noise_frac_bits); }

struct Cell {
  std::uint32_t i0, i1;  // table indices of the cell's two lattice planes
  std::int64_t d;        // offset from the lower plane, Q16.16 in [0, 1)
};

Cell cell_of(std::int64_t coordinate, std::int64_t period) {
  const std::int64_t base = coordinate >> noise_frac_bits;  // floor: >> rounds down (C++20)
  return {lattice_index(base, period), lattice_index(base + 1, period), coordinate & (noise_one - 1)};
}

}  // namespace

PerlinNoise::PerlinNoise(std::uint64_t seed) {
  std::array<std::uint8_t, 256> shuffled{};
  std::iota(shuffled.begin(), shuffled.end(), std::uint8_t{0});
  Random random(seed);
  // Fisher-Yates, drawing from facet's own generator so every CPU shuffles alike.
  for (std::uint32_t i = 255; i > 0; --i) std::swap(shuffled[i], shuffled[random.next_below(i + 1)]);
  for (std::uint32_t i = 0; i < 512; ++i) ntab_[i] = shuffled[i & 255u];
}

std::int32_t PerlinNoise::noise(NoisePoint p, std::uint32_t period) const {
  const Cell cx = cell_of(p.x, period), cy = cell_of(p.y, period), cz = cell_of(p.z, period);
  // Book 4.7.5: gradient . (offset from the corner), for corner (ix + a, iy + b, iz + c).
  const auto corner = [&](int a, int b, int c) -> std::int64_t {
    const std::uint32_t ix = a ? cx.i1 : cx.i0, iy = b ? cy.i1 : cy.i0, iz = c ? cz.i1 : cz.i0;
    const Gradient& g = gradients[ntab_[ntab_[ntab_[ix] + iy] + iz] & 15u];  // the nested hash of 4.7.4
    return g.x * (cx.d - a * noise_one) + g.y * (cy.d - b * noise_one) + g.z * (cz.d - c * noise_one);
  };
  const std::int64_t wx = fade(cx.d), wy = fade(cy.d), wz = fade(cz.d);
  const std::int64_t x00 = lerp(wx, corner(0, 0, 0), corner(1, 0, 0));
  const std::int64_t x10 = lerp(wx, corner(0, 1, 0), corner(1, 1, 0));
  const std::int64_t x01 = lerp(wx, corner(0, 0, 1), corner(1, 0, 1));
  const std::int64_t x11 = lerp(wx, corner(0, 1, 1), corner(1, 1, 1));
  const std::int64_t y0 = lerp(wy, x00, x10);
  const std::int64_t y1 = lerp(wy, x01, x11);
  return static_cast<std::int32_t>(lerp(wz, y0, y1));
}

std::int32_t PerlinNoise::turbulence(NoisePoint p, std::uint32_t octaves, std::uint32_t period) const {
  FACET_CHECK(octaves >= 1 && octaves <= max_turbulence_octaves, "turbulence: octaves must be 1..16");
  FACET_CHECK(period <= max_noise_period, "turbulence: period must be at most 65536");
  std::int64_t sum = 0;
  std::uint64_t octave_period = period;
  for (std::uint32_t k = 0; k < octaves; ++k) {
    const NoisePoint scaled{p.x * (std::int64_t{1} << k), p.y * (std::int64_t{1} << k), p.z * (std::int64_t{1} << k)};
    const std::int64_t n = noise(scaled, static_cast<std::uint32_t>(octave_period));
    sum += (n < 0 ? -n : n) >> k;
    octave_period *= 2;
  }
  return static_cast<std::int32_t>(sum);
}

}  // namespace facet
