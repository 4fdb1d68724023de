// Procedural textures (book chapter 11) generated once at load time into plain
// RGBA8 texels, so they reach a backend through the same TextureDesc as an image
// from a file: greyscale noise and turbulence, marble, wood rings and the dots of
// listing 11.3. Like runtime/math/noise.h, every step is integer (Q16.16; sin from fixed.h's
// table, sqrt by integer arithmetic): a descriptor gives the same bytes on every
// CPU and in the float and the fixed-point build alike.
//
// Texel (x, y) samples the pattern at u = (x + 0.5) / width, v = (y + 0.5) /
// height, rows top to bottom; (u, v) is scaled by `scale` into pattern space,
// whose third coordinate is `w` (book 11.1.1: a surface with two mapping
// coordinates "must choose to set the third to some arbitrary value").
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "runtime/backend/backend_types.h"
#include "runtime/core/error.h"

namespace facet {

enum class ProceduralPattern : std::uint8_t {
  noise = 0,   // 0.5 (noise + 1), clamped to [0, 1]: the book's remapped fNoise
  turbulence,  // turbulence, clamped to [0, 1]
  marble,      // 0.5 (1 + sin(2 pi (s + distortion * turbulence))), s = u * scale: veined stripes
  wood,        // rings around the texture's centre: frac(r + distortion * turbulence), r = distance * scale
  dots,        // listing 11.3: a sphere of radius 0.25 per unit cell, with a soft edge of 0.05
};

using Rgba8Texel = std::array<std::uint8_t, 4>;

inline constexpr std::uint32_t max_procedural_size = 4096;

struct ProceduralTextureDesc {
  ProceduralPattern pattern = ProceduralPattern::marble;
  std::uint32_t width = 64, height = 64;  // 1..max_procedural_size each
  std::uint64_t seed = 1;                 // of the noise's permutation table
  // The pattern's value 0 maps to color0 and 1 to color1, mixed per channel in
  // between. dots: color0 is the background, color1 the dot.
  Rgba8Texel color0 = {0, 0, 0, 255};
  Rgba8Texel color1 = {255, 255, 255, 255};
  // Pattern units across the texture: lattice cells of the noise (marble: also
  // its stripes), rings from centre to edge for wood, the listing's texture
  // coordinates for dots (which it scales by 0.8 again, so 5 makes 4 cells).
  // In (0, 1024]; converted once to Q16.16, which every CPU does alike.
  float scale = 4.0f;
  float w = 0.5f;           // the third pattern coordinate, in [-1024, 1024]; dots: 0.5 cuts each sphere at its centre
  float distortion = 1.0f;  // marble and wood: the turbulence's weight, in stripes or rings, in [0, 64]
  std::uint32_t octaves = 4;  // turbulence, marble, wood: 1..max_turbulence_octaves (noise.h)
  // The texture repeats seamlessly (noise lattice taken mod the period). Needs a
  // whole number of pattern periods across it: an integer scale (dots: scale
  // * 0.8 an integer). Wood's rings are not periodic and refuse it.
  bool tileable = false;
};

// Texels owned by the caller, in the layout TextureDesc takes.
struct ProceduralImage {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba8;  // width * height * 4 bytes, rows top to bottom

  // A descriptor pointing into rgba8 (format rgba8, wrap repeat, the rest its
  // defaults); valid while this image lives unchanged.
  TextureDesc desc(const char* label = nullptr) const;
};

// invalid_argument, naming the field, when a size is 0 or above 4096 or another
// field is outside its range above.
Result<ProceduralImage> generate_procedural_texture(const ProceduralTextureDesc& desc);

}  // namespace facet
