// Perlin gradient noise in 3D (book 4.7, L3151-3296) and turbulence, the sum of
// octaves of |noise| that most of chapter 11's textures are built on. Used at
// load time to generate procedural textures
// (runtime/assets/procedural/procedural_texture.h) and every step by the
// particles' turbulence (runtime/particles/affectors.h): pure math, so both
// take it from here.
//
// ALL INTEGER: coordinates and results are Q16.16 (65536 is 1.0), the
// permutation table is shuffled by facet::Random, and nothing touches floating
// point, so the same seed gives the same bits on every CPU and in both the float
// and the fixed-point build.
//
// What the book leaves open or gets wrong (../shared/reference/BOOK-MAP.md,
// section 5):
// - linear interpolation is a + w (b - a), not the listing's w a + (1 - w) b,
//   which weights the cell's ends the wrong way round (L3275-3290);
// - the raw noise is signed: it is 0 at every lattice point and lies within
//   [-2, 2] (each corner's gradient . offset does, and the interpolation only
//   takes convex combinations of them); dense samples stay within +-1.05 (about
//   +-0.94 seen; tests/procedural checks +-1.05). The book's [0, 1] (L3169) is the caller's remap 0.5 (n + 1).
#pragma once

#include <array>
#include <cstdint>

namespace facet {

inline constexpr int noise_frac_bits = 16;
inline constexpr std::int32_t noise_one = std::int32_t{1} << noise_frac_bits;  // 1.0 in Q16.16

// A point in noise space, Q16.16 per axis: one lattice cell is noise_one wide.
struct NoisePoint {
  std::int64_t x = 0, y = 0, z = 0;
};

inline constexpr std::uint32_t max_turbulence_octaves = 16;
inline constexpr std::uint32_t max_noise_period = 65536;  // so 16 octaves of doubling fit 32 bits

class PerlinNoise {
 public:
  // The permutation table Ntab (book 4.7.4): 0..255 shuffled with Random(seed),
  // then doubled to 512 entries so the nested hash never indexes past its end.
  explicit PerlinNoise(std::uint64_t seed);

  // Gradient noise at p, in Q16.16 within [-2, 2] (see above); exactly 0 where p
  // is a lattice point. period 0: the lattice repeats every 256 cells (the
  // table's own period); period n > 0: lattice indices are taken mod n, so the
  // noise repeats every n cells along each axis (a tileable texture).
  // |p.x|, |p.y|, |p.z| < 2^46 (so octaves can double them without overflow).
  std::int32_t noise(NoisePoint p, std::uint32_t period = 0) const;

  // sum over octave k < octaves of |noise(2^k p)| / 2^k (period doubling with
  // it), in Q16.16 within [0, 4): 1/f noise (book 11.1.1, listing 11.2).
  // 1 <= octaves <= max_turbulence_octaves, period <= max_noise_period (FACET_CHECK).
  std::int32_t turbulence(NoisePoint p, std::uint32_t octaves, std::uint32_t period = 0) const;

 private:
  std::array<std::uint8_t, 512> ntab_{};
};

}  // namespace facet
