#include "runtime/particles/sprites.h"

namespace facet {

std::vector<std::uint8_t> soft_dot_pixels() {
  constexpr std::int64_t n = soft_dot_size;
  std::vector<std::uint8_t> pixels(n * n * 2);
  for (std::int64_t y = 0; y < n; ++y) {
    for (std::int64_t x = 0; x < n; ++x) {
      // Distance from the centre in half texels: the centre is at (n, n).
      const std::int64_t dx = 2 * x + 1 - n, dy = 2 * y + 1 - n;
      const std::int64_t r2 = dx * dx + dy * dy;  // over n^2 is (r / radius)^2
      const std::int64_t fall = r2 >= n * n ? 0 : n * n - r2;
      const std::int64_t alpha = (fall * fall * 255 + (n * n * n * n) / 2) / (n * n * n * n);
      pixels[(y * n + x) * 2] = 255;
      pixels[(y * n + x) * 2 + 1] = static_cast<std::uint8_t>(alpha);
    }
  }
  return pixels;
}

}  // namespace facet
