// The sRGB transfer functions in double precision, for tests that work out by
// hand what a linear colour looks like once the pipeline has encoded it
// (backends/soft/color_pipeline.h), and the other way round.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace facet::test {

inline double srgb_to_linear(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }
inline double linear_to_srgb(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

// A linear level (0..255) as the stored 8-bit value it encodes to, unrounded.
inline double stored_level(double linear_level) {
  return linear_to_srgb(std::clamp(linear_level, 0.0, 255.0) / 255.0) * 255.0;
}

// The linear [0, 1] colour that is stored as the 8-bit value s: a material or
// vertex colour given this way comes out of the pipeline as s.
inline float linear_of_stored(std::uint8_t s) { return float(srgb_to_linear(s / 255.0)); }

// Whether the stored value lies within the encodings of linear_level +- tolerance
// (linear levels), widened by one stored level for the final rounding.
inline ::testing::AssertionResult stored_matches_linear(int stored, double linear_level, double tolerance) {
  const double lo = std::floor(stored_level(linear_level - tolerance)) - 1;
  const double hi = std::ceil(stored_level(linear_level + tolerance)) + 1;
  if (stored >= lo && stored <= hi) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "stored " << stored << " is not the encoding of linear " << linear_level
                                       << " +- " << tolerance << " (expected " << lo << ".." << hi << ")";
}

}  // namespace facet::test
