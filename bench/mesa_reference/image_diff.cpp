#include "bench/mesa_reference/image_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace facet::mesa_reference {
namespace {

// PSNR of 8-bit channels from the summed squared error over `samples` channel values.
double psnr_db(std::uint64_t squared_error, std::uint64_t samples) {
  if (squared_error == 0) return std::numeric_limits<double>::infinity();
  const double mse = double(squared_error) / double(samples);
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace

Result<ImageDiff> diff_images(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height)
    return make_error(ErrorCode::invalid_argument, "the images differ in size: " + std::to_string(a.width) + "x" +
                                                       std::to_string(a.height) + " and " + std::to_string(b.width) +
                                                       "x" + std::to_string(b.height));
  if (a.width <= 0 || a.height <= 0) return make_error(ErrorCode::invalid_argument, "the images are empty");
  ImageDiff diff;
  std::uint64_t sum[3] = {0, 0, 0};
  std::uint64_t squared = 0;
  for (std::int32_t y = 0; y < a.height; ++y) {
    for (std::int32_t x = 0; x < a.width; ++x) {
      const Rgba8 p = a.pixel(x, y), q = b.pixel(x, y);
      const int d[3] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)};
      for (int c = 0; c < 3; ++c) {
        sum[c] += std::uint64_t(d[c]);
        squared += std::uint64_t(d[c] * d[c]);
      }
      const int largest = std::max({d[0], d[1], d[2]});
      diff.max_diff = std::max(diff.max_diff, largest);
      if (largest > threshold) ++diff.pixels_off;
    }
  }
  diff.pixels = std::uint64_t(a.width) * std::uint64_t(a.height);
  for (int c = 0; c < 3; ++c) diff.mean_abs[c] = double(sum[c]) / double(diff.pixels);
  diff.psnr_db = psnr_db(squared, 3 * diff.pixels);
  return diff;
}

}  // namespace facet::mesa_reference
