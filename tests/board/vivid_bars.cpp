// The colours of vivid's 75% colour bars (vivid_bars.h).
#include "tests/board/vivid_bars.h"

#include <cmath>

namespace facet::board {

const std::array<ColourBar, 8>& colour_bars_75() {
  static const std::array<ColourBar, 8> bars = {{{"white", {191, 191, 191}},
                                                 {"yellow", {191, 191, 0}},
                                                 {"cyan", {0, 191, 191}},
                                                 {"green", {0, 191, 0}},
                                                 {"magenta", {191, 0, 191}},
                                                 {"red", {191, 0, 0}},
                                                 {"blue", {0, 0, 191}},
                                                 {"black", {0, 0, 0}}}};
  return bars;
}

Ycbcr8 to_ycbcr(Rgb8 rgb, bool bt709, bool full_range) {
  const double kr = bt709 ? 0.2126 : 0.299, kb = bt709 ? 0.0722 : 0.114;
  const double r = rgb.r / 255.0, g = rgb.g / 255.0, b = rgb.b / 255.0;
  const double y = kr * r + (1.0 - kr - kb) * g + kb * b;
  const double cb = (b - y) / (2.0 * (1.0 - kb)), cr = (r - y) / (2.0 * (1.0 - kr));
  const double y_scale = full_range ? 255.0 : 219.0, y_offset = full_range ? 0.0 : 16.0;
  const double c_scale = full_range ? 255.0 : 224.0;
  return {static_cast<int>(std::lround(y_offset + y_scale * y)), static_cast<int>(std::lround(128.0 + c_scale * cb)),
          static_cast<int>(std::lround(128.0 + c_scale * cr))};
}

}  // namespace facet::board
