// How far two pictures of one scene are apart, in the terms of issue 5's bar
// (SOFT-PEERS.md §1, "equivalence check"): the share of pixels with any colour
// channel off by more than a threshold (24 levels of 255), the mean absolute
// difference per channel, the largest difference and the peak signal-to-noise
// ratio. Colour channels only: an XRGB picture has no alpha to compare.
#pragma once

#include <cstdint>
#include <limits>

#include "runtime/backend/image.h"
#include "runtime/core/error.h"

namespace facet::mesa_reference {

struct ImageDiff {
  std::uint64_t pixels = 0;
  std::uint64_t pixels_off = 0;    // some channel differs by more than the threshold
  double mean_abs[3] = {0, 0, 0};  // r, g, b, in levels
  int max_diff = 0;                // over every pixel and channel
  // 10 log10(255^2 / MSE), the MSE over every pixel's r, g and b, in dB; +infinity
  // for identical pictures (no error to divide by), which every ">= bar" passes
  // and printf writes as "inf".
  double psnr_db = std::numeric_limits<double>::infinity();
  double off_percent() const { return pixels ? 100.0 * double(pixels_off) / double(pixels) : 0.0; }
};

// Compares decoded 8-bit channels, so the two may be in different pixel formats.
// invalid_argument for different sizes or an empty image.
Result<ImageDiff> diff_images(const Image& a, const Image& b, int threshold);

}  // namespace facet::mesa_reference
