// The built-in particle sprite (ParticleSprite::soft_dot): a white round dot
// whose alpha falls smoothly from 1 at the centre to 0 at the edge, as book
// 6.7's monochrome sprite bitmaps (white takes the particle's colour, alpha
// makes the shape), stored luminance-alpha (2 bytes a texel) to save memory.
#pragma once

#include <cstdint>
#include <vector>

namespace facet {

constexpr std::uint32_t soft_dot_size = 32;

// soft_dot_size^2 texels, la88, rows top to bottom: alpha (1 - r^2)^2 of the
// distance r from the centre over the radius, in integers, 0 outside.
std::vector<std::uint8_t> soft_dot_pixels();

}  // namespace facet
