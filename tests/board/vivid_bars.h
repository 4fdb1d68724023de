// What vivid's default test pattern should be: v4l2-tpg's "75% Colorbar"
// (v4l2-tpg-core.c), eight bars of equal width across the frame, white,
// yellow, cyan, green, magenta, red, blue and black, whose R'G'B' values are
// v4l2-tpg-colors.c's (191 for a 75% channel, 0 for an absent one), and their
// Y'CbCr values for a capture format's encoding and quantization.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace facet::board {

struct Rgb8 {
  int r, g, b;
};

struct Ycbcr8 {
  int y, cb, cr;
};

struct ColourBar {
  const char* name;
  Rgb8 rgb;
};

// The bars of v4l2-tpg's 75% colour bar pattern, left to right.
const std::array<ColourBar, 8>& colour_bars_75();

// R'G'B' to 8-bit Y'CbCr by the BT.601 (`bt709` false) or BT.709 matrix, in
// limited (16-235, 16-240) or full range.
Ycbcr8 to_ycbcr(Rgb8 rgb, bool bt709, bool full_range);

}  // namespace facet::board
