#include "runtime/assets/procedural/procedural_texture.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "runtime/math/fixed.h"
#include "runtime/math/noise.h"

namespace facet {
namespace {

constexpr std::int64_t one = noise_one;
constexpr std::int64_t half = one / 2;

// The descriptor's numbers in Q16.16, and the lattice period when tileable.
struct Params {
  std::int64_t scale = 0, w = 0, distortion = 0;
  std::uint32_t period = 0;  // 0: not tiled
};

std::int64_t to_q16(float value) { return math::Fixed16(value).raw(); }

Error invalid(const std::string& what) {
  return make_error(ErrorCode::invalid_argument, "procedural texture: " + what);
}

Status check_ranges(const ProceduralTextureDesc& d) {
  if (d.width == 0 || d.height == 0 || d.width > max_procedural_size || d.height > max_procedural_size)
    return invalid("width and height must be 1..4096, not " + std::to_string(d.width) + "x" + std::to_string(d.height));
  if (d.pattern > ProceduralPattern::dots) return invalid("unknown pattern");
  // Written so that NaN fails each test too.
  if (!(d.scale > 0.0f && d.scale <= 1024.0f)) return invalid("scale must be in (0, 1024]");
  if (!(d.w >= -1024.0f && d.w <= 1024.0f)) return invalid("w must be in [-1024, 1024]");
  if (!(d.distortion >= 0.0f && d.distortion <= 64.0f)) return invalid("distortion must be in [0, 64]");
  if (d.octaves < 1 || d.octaves > max_turbulence_octaves) return invalid("octaves must be 1..16");
  return {};
}

// A whole number of pattern periods across the texture, or why not.
Result<std::uint32_t> tile_period(const ProceduralTextureDesc& d, std::int64_t scale) {
  if (d.pattern == ProceduralPattern::wood) return invalid("wood rings cannot be tileable");
  if (d.pattern == ProceduralPattern::dots) {
    if ((scale * 4) % (5 * one) != 0) return invalid("tileable dots need scale * 0.8 to be an integer");
    return std::uint32_t{0};  // the dots repeat by themselves; they use no noise
  }
  if (scale % one != 0) return invalid("tileable noise needs an integer scale");
  return static_cast<std::uint32_t>(scale / one);
}

Result<Params> make_params(const ProceduralTextureDesc& d) {
  if (Status s = check_ranges(d); !s) return s.error();
  Params p{to_q16(d.scale), to_q16(d.w), to_q16(d.distortion), 0};
  if (d.tileable) {
    Result<std::uint32_t> period = tile_period(d, p.scale);
    if (!period) return period.error();
    p.period = *period;
  }
  return p;
}

// floor(sqrt(n)), bit by bit: integer only, so the same on every CPU.
std::int64_t isqrt(std::uint64_t n) {
  std::uint64_t root = 0;
  for (std::uint64_t bit = std::uint64_t{1} << 62; bit != 0; bit >>= 2) {
    if (n >= root + bit) {
      n -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
  }
  return static_cast<std::int64_t>(root);
}

std::int64_t clamp_unit(std::int64_t v) { return std::clamp<std::int64_t>(v, 0, one); }

// sin(2 pi turns), turns in Q16.16, by fixed.h's table (no libm, no float).
std::int64_t sin_turns(std::int64_t turns) {
  constexpr std::int64_t two_pi = 411775;  // round(2 pi * 65536)
  const auto angle = math::Fixed16::from_raw(static_cast<std::int32_t>((turns * two_pi) >> 16));
  return math::sin(angle).raw();
}

// Listing 11.3 in Q16.16: the listing scales u and v by 0.8, takes the offset
// from the unit cell's centre and colours a sphere of radius 0.25 with a linear
// ramp over the next 0.05 (EDGE). Returns the dot's weight: 1 inside, 0 outside.
std::int64_t dot_weight(NoisePoint p) {
  const auto centred = [](std::int64_t c) { return (c & (one - 1)) - half; };  // u - floor(u) - 0.5
  const std::int64_t du = centred(p.x * 4 / 5), dv = centred(p.y * 4 / 5), dw = centred(p.z);
  const std::int64_t r = isqrt(static_cast<std::uint64_t>(du * du + dv * dv + dw * dw));  // Q32 -> Q16
  constexpr std::int64_t radius = one / 4;
  const std::int64_t ramp = (r - radius) * 20;  // (r - radius) / EDGE; EDGE = 1/20 exactly
  if (ramp < 0) return one;
  return ramp < one ? one - ramp : 0;
}

// The pattern's value in [0, 1] (Q16.16) at pattern-space point p; u, v are the
// texture coordinates (wood needs the texture's centre).
std::int64_t pattern_value(const ProceduralTextureDesc& d, const Params& k, const PerlinNoise& noise, NoisePoint p,
                           std::int64_t u, std::int64_t v) {
  switch (d.pattern) {
    case ProceduralPattern::noise: return clamp_unit((noise.noise(p, k.period) + one) / 2);
    case ProceduralPattern::turbulence: return clamp_unit(noise.turbulence(p, d.octaves, k.period));
    case ProceduralPattern::marble: {
      const std::int64_t turns = p.x + ((k.distortion * noise.turbulence(p, d.octaves, k.period)) >> 16);
      return (sin_turns(turns) + one) / 2;
    }
    case ProceduralPattern::wood: {
      const std::int64_t dx = ((u - half) * k.scale) >> 16, dy = ((v - half) * k.scale) >> 16;
      const std::int64_t r = isqrt(static_cast<std::uint64_t>(dx * dx + dy * dy));
      const std::int64_t rings = r + ((k.distortion * noise.turbulence(p, d.octaves, k.period)) >> 16);
      const std::int64_t frac = rings & (one - 1);
      return one - std::abs(2 * frac - one);  // a triangle wave: dark ring edges, light ring middles
    }
    case ProceduralPattern::dots: return dot_weight(p);
  }
  return 0;
}

// c0 + (c1 - c0) * weight, rounded, per channel.
void put_texel(std::uint8_t* out, const Rgba8Texel& c0, const Rgba8Texel& c1, std::int64_t weight) {
  for (int c = 0; c < 4; ++c) {
    const std::int64_t difference = std::int64_t{c1[c]} - c0[c];
    out[c] = static_cast<std::uint8_t>(c0[c] + ((difference * weight + half) >> 16));
  }
}

// (2 i + 1) / (2 n) in Q16.16: the texel centre's texture coordinate.
std::int64_t texel_centre(std::uint32_t i, std::uint32_t n) {
  return ((2 * std::int64_t{i} + 1) * one) / (2 * std::int64_t{n});
}

}  // namespace

TextureDesc ProceduralImage::desc(const char* label) const {
  TextureDesc d;
  d.pixels = rgba8.data();
  d.width = width;
  d.height = height;
  d.format = TextureFormat::rgba8;
  d.label = label;
  return d;
}

Result<ProceduralImage> generate_procedural_texture(const ProceduralTextureDesc& desc) {
  Result<Params> params = make_params(desc);
  if (!params) return params.error();
  const Params& k = *params;
  const PerlinNoise noise(desc.seed);
  ProceduralImage image{desc.width, desc.height, std::vector<std::uint8_t>(std::size_t{desc.width} * desc.height * 4)};
  std::uint8_t* out = image.rgba8.data();
  for (std::uint32_t y = 0; y < desc.height; ++y) {
    const std::int64_t v = texel_centre(y, desc.height);
    for (std::uint32_t x = 0; x < desc.width; ++x, out += 4) {
      const std::int64_t u = texel_centre(x, desc.width);
      const NoisePoint p{(u * k.scale) >> 16, (v * k.scale) >> 16, k.w};
      put_texel(out, desc.color0, desc.color1, pattern_value(desc, k, noise, p, u, v));
    }
  }
  return image;
}

}  // namespace facet
