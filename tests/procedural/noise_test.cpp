// Perlin noise (book 4.7): zero at lattice points, continuous across cells (the
// book's linInt erratum breaks both), within its documented range, reproducible
// per seed, periodic when asked; turbulence as the sum of octaves it promises.
#include "runtime/math/noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

namespace facet {
namespace {

constexpr std::int64_t one = noise_one;

// A scattered, reproducible set of points: a simple LCG, not the noise's own generator.
NoisePoint scattered(std::uint32_t i, std::int64_t span_cells) {
  std::uint64_t s = 0x9E3779B97F4A7C15ull * (i + 1);
  const auto next = [&] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::int64_t>((s >> 20) % static_cast<std::uint64_t>(2 * span_cells * one)) - span_cells * one;
  };
  const std::int64_t x = next(), y = next();
  return {x, y, next()};
}

TEST(PerlinNoise, IsZeroAtEveryLatticePoint) {
  for (std::uint64_t seed : {1ull, 2ull, 12345ull}) {
    const PerlinNoise noise(seed);
    for (int x = -6; x <= 6; ++x)
      for (int y = -6; y <= 6; ++y)
        for (int z = -3; z <= 3; ++z) {
          const NoisePoint p{x * one, y * one, z * one};
          ASSERT_EQ(noise.noise(p), 0) << x << " " << y << " " << z;
          ASSERT_EQ(noise.noise(p, 5), 0) << x << " " << y << " " << z;
        }
  }
}

TEST(PerlinNoise, IsNotZeroBetweenLatticePoints) {
  const PerlinNoise noise(1);
  int nonzero = 0;
  for (std::uint32_t i = 0; i < 1000; ++i) nonzero += noise.noise(scattered(i, 20)) != 0;
  EXPECT_GT(nonzero, 990);
}

// Stepping 1/1024 of a cell changes the noise by at most 1/64 (a slope of 16,
// several times the steepest the function has). The steps straddle cell faces
// on every axis, where the reversed linInt of the book's listing jumps by up to 2.
TEST(PerlinNoise, SmallStepsGiveSmallChanges) {
  const PerlinNoise noise(3);
  constexpr std::int64_t step = one / 1024;
  std::int64_t largest = 0;
  for (std::uint32_t i = 0; i < 300; ++i) {
    const NoisePoint p = scattered(i, 8);
    for (std::int64_t face = -2; face <= 2; ++face) {
      const std::int64_t at = (p.x / one) * one + face * one;  // a cell face in x
      for (std::int64_t k = -3; k <= 3; ++k) {
        const NoisePoint a{at + k * step, p.y, p.z}, b{at + (k + 1) * step, p.y, p.z};
        const NoisePoint c{p.x, at + k * step, p.z}, d{p.x, at + (k + 1) * step, p.z};
        const NoisePoint e{p.x, p.y, at + k * step}, f{p.x, p.y, at + (k + 1) * step};
        largest = std::max({largest, std::abs(std::int64_t{noise.noise(a)} - noise.noise(b)),
                            std::abs(std::int64_t{noise.noise(c)} - noise.noise(d)),
                            std::abs(std::int64_t{noise.noise(e)} - noise.noise(f))});
      }
    }
  }
  EXPECT_LE(largest, one / 64);
  EXPECT_GT(largest, 0);
}

// Dense sampling: inside the guaranteed [-2, 2] and the observed +-1.05 that the
// header states, and spreading over most of it (not a near-constant function).
TEST(PerlinNoise, StaysInItsDocumentedRange) {
  const PerlinNoise noise(4);
  std::int32_t low = 0, high = 0;
  constexpr std::int64_t step = one / 16;
  for (std::int64_t x = 0; x < 8 * one; x += step)
    for (std::int64_t y = 0; y < 8 * one; y += step)
      for (std::int64_t z = 0; z < 4 * one; z += step) {
        const std::int32_t n = noise.noise({x + 37, y + 11, z + 5});
        low = std::min(low, n);
        high = std::max(high, n);
      }
  EXPECT_GE(low, -one * 105 / 100);
  EXPECT_LE(high, one * 105 / 100);
  EXPECT_LT(low, -one * 7 / 10);
  EXPECT_GT(high, one * 7 / 10);
}

TEST(PerlinNoise, TheSameSeedGivesTheSameValuesAndAnotherSeedOthers) {
  const PerlinNoise a(77), b(77), c(78);
  int differing = 0;
  for (std::uint32_t i = 0; i < 500; ++i) {
    const NoisePoint p = scattered(i, 50);
    ASSERT_EQ(a.noise(p), b.noise(p));
    differing += a.noise(p) != c.noise(p);
  }
  EXPECT_GT(differing, 450);
}

TEST(PerlinNoise, RepeatsEveryPeriodCellsWhenAskedAndEvery256Otherwise) {
  const PerlinNoise noise(9);
  for (std::uint32_t i = 0; i < 300; ++i) {
    const NoisePoint p = scattered(i, 30);
    const std::int32_t n = noise.noise(p, 6);
    EXPECT_EQ(noise.noise({p.x + 6 * one, p.y, p.z}, 6), n);
    EXPECT_EQ(noise.noise({p.x, p.y - 12 * one, p.z}, 6), n);
    EXPECT_EQ(noise.noise({p.x, p.y, p.z + 6 * one}, 6), n);
    EXPECT_EQ(noise.noise({p.x + 256 * one, p.y, p.z - 256 * one}), noise.noise(p));
  }
  // Without a period, 6 cells along is somewhere else.
  int differing = 0;
  for (std::uint32_t i = 0; i < 300; ++i) {
    const NoisePoint p = scattered(i, 30);
    differing += noise.noise(p) != noise.noise({p.x + 6 * one, p.y, p.z});
  }
  EXPECT_GT(differing, 250);
}

TEST(Turbulence, IsTheSumOfOctavesOfAbsoluteNoise) {
  const PerlinNoise noise(5);
  for (std::uint32_t i = 0; i < 200; ++i) {
    const NoisePoint p = scattered(i, 10);
    std::int64_t sum = 0;
    for (int k = 0; k < 5; ++k) {
      const std::int32_t n = noise.noise({p.x << k, p.y << k, p.z << k}, 3u << k);
      sum += std::abs(n) >> k;
    }
    ASSERT_EQ(noise.turbulence(p, 5, 3), sum);
    ASSERT_EQ(noise.turbulence(p, 1), std::abs(noise.noise(p)));
    const std::int32_t t = noise.turbulence(p, max_turbulence_octaves);
    ASSERT_GE(t, 0);
    ASSERT_LT(t, 4 * one);
  }
}

}  // namespace
}  // namespace facet
