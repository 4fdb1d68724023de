// How a triangle's visible fragments get their colour, chosen once per triangle
// so that the span loop (span_rasterizer.cpp) carries no per-pixel test of the
// draw's state: a shader is a small object called with the pixel's cursor.
//
// The general shader does everything fragment.h and pixel_lighting.h can do.
// The others are the commonest kinds written out, each giving exactly the
// general shader's bytes where it is chosen:
//   flat      one colour for the whole triangle;
//   gouraud   interpolated colour, constant alpha, no texture;
//   textured  the same times a texel of the nearest fast path (texture_sampler.h).
// They are chosen only for triangles whose values need no clamp (in_range()):
// colour channels whose vertex values are inside [0, 1], where the interpolated
// value (a convex combination, span_interpolation.h) is too, and depths far
// enough from the ends of the range that the stepped depth cannot leave it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "backends/soft/fragment.h"
#include "backends/soft/pixel_lighting.h"
#include "backends/soft/span_interpolation.h"

namespace facet::soft {

// One colour channel straight from the weights to linear 8.4: with f_i the
// vertices' 16.16 values, floor((f_0 + 2^11 + (t_1 d_1 + t_2 d_2) / 2^28) / 2^12)
// as one shift of one sum, which is linear_from_varying(interpolate_varying())
// bit for bit (nested floor divisions by positive integers are one floor
// division) without its clamp, for a channel in range.
struct LinearChannel {
  std::int64_t base, d1, d2;  // (f_0 + 2^11) 2^28, f_1 - f_0, f_2 - f_0

  LinearChannel(const TriangleInterpolants& ip, int i)
      : base((ip.base[i] + (1 << 11)) * (std::int64_t(1) << barycentric_bits)), d1(ip.d1[i]), d2(ip.d2[i]) {}

  // As an index (into the encode table): no 32-bit value to widen per pixel.
  [[gnu::always_inline]] std::size_t at(PixelWeights w) const {
    return std::size_t((base + w.t1 * d1 + w.t2 * d2) >> (barycentric_bits + varying_frac_bits - linear_frac_bits));
  }
};

// Whether a triangle may take a shader that clamps nothing: every vertex depth
// far enough from either end (the stepped depth strays from the vertices' range
// by under 2^14 units, span_interpolation.h) and, where `rgb`, every vertex
// colour inside [0, 1] (raster_types.h's UnclampedBits, set when snapped).
template <bool Rgb>
bool in_range(const TriangleSetup& t) {
  constexpr std::uint32_t need = unclamped_depth | (Rgb ? unclamped_rgb : 0u);
  return (t.v[0].screen.unclamped & t.v[1].screen.unclamped & t.v[2].screen.unclamped & need) == need;
}

struct FlatShader {
  static constexpr bool clamps_depth = false;
  Rgba8 color;

  [[gnu::always_inline]] Rgba8 operator()(const TriangleInterpolants&, const SpanCursor&) const { return color; }
};

struct GouraudShader {
  static constexpr bool clamps_depth = false;
  LinearChannel r, g, b;
  std::uint8_t alpha;

  explicit GouraudShader(const TriangleInterpolants& ip)
      : r(ip, varying_r), g(ip, varying_g), b(ip, varying_b), alpha(to_channel(ip.base[varying_a])) {}

  [[gnu::always_inline]] Rgba8 operator()(const TriangleInterpolants& ip, const SpanCursor& at) const {
    const PixelWeights w = at.weights(ip);
    return {srgb_encode_table[r.at(w)], srgb_encode_table[g.at(w)], srgb_encode_table[b.at(w)], alpha};
  }
};

struct TexturedShader {
  static constexpr bool clamps_depth = false;
  GouraudShader color;
  RepeatPow2Nearest texels;
  const std::uint32_t* decode;

  TexturedShader(const TriangleInterpolants& ip, const RepeatPow2Nearest& texels, const SoftTexture& texture)
      : color(ip), texels(texels), decode(texture.decode) {}

  [[gnu::always_inline]] Rgba8 operator()(const TriangleInterpolants& ip, const SpanCursor& at) const {
    const PixelWeights w = at.weights(ip);
    const Rgba8 t = texels(interpolate_varying(ip, w, varying_u), interpolate_varying(ip, w, varying_v));
    return {encode_srgb(modulate_linear(std::int32_t(color.r.at(w)), decode[t.r])),
            encode_srgb(modulate_linear(std::int32_t(color.g.at(w)), decode[t.g])),
            encode_srgb(modulate_linear(std::int32_t(color.b.at(w)), decode[t.b])), modulate(color.alpha, t.a)};
  }
};

// Everything: the fragment's 16.16 varyings (raster_types.h's order; those of
// groups the draw does not read undefined) through fragment.h's colour
// assembly, or per-pixel lighting first. Only loops compiled with MayLight
// call the lighting, so that the others keep it out of theirs.
template <bool MayLight>
struct GeneralShader {
  static constexpr bool clamps_depth = true;
  const RasterState& state;
  std::int64_t* varyings;  // max_varyings, starting from the triangle's base values
  const RepeatPow2Nearest* fast_texels;

  [[gnu::always_inline]] Rgba8 operator()(const TriangleInterpolants& ip, const SpanCursor& at) const {
    if (!ip.groups) return state.flat_color;
    interpolate_varyings(ip, at.weights(ip), varyings);
    if constexpr (MayLight) {
      if (state.lighting) return lit(state, varyings);
    }
    if (fast_texels) return fragment_color(state, varyings, *fast_texels);
    return fragment_color(state, varyings);
  }

  // A fragment lit per pixel: the unlit colour lit from the interpolated normal
  // and position, on a copy, since `varyings` keeps the triangle's constant
  // values from pixel to pixel.
  [[gnu::noinline]] static Rgba8 lit(const RasterState& state, const std::int64_t* varyings) {
    std::int64_t copy[max_varyings];
    std::copy(varyings, varyings + max_varyings, copy);
    light_pixel(*state.lighting, state.lighting_back, copy);
    return fragment_color(state, copy);
  }
};

}  // namespace facet::soft
