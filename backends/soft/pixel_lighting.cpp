#include "backends/soft/pixel_lighting.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "backends/soft/specular_power.h"

namespace facet::soft {
namespace {

constexpr std::int64_t one = std::int64_t(1) << 16;  // 1.0 in 16.16
constexpr std::int64_t full_channel = 255 * one;     // 255 in 16.16

// 1/sqrt(w) for w = (i + 64.5) / 256, i in [0, 192): w in [0.25, 1), in 2.30.
// The compiler's sqrt is correctly rounded, so the table is the same everywhere.
constexpr std::array<std::uint32_t, 192> inverse_sqrt_table = [] {
  std::array<std::uint32_t, 192> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double w = (double(i) + 64.5) / 256.0;
    double r = 1.0;  // Newton on 1/sqrt: converges from 1 for w in [0.25, 1)
    for (int k = 0; k < 12; ++k) r = r * (3.0 - w * r * r) / 2.0;
    t[i] = std::uint32_t(r * double(1 << 30) + 0.5);
  }
  return t;
}();

// 1/sqrt(x) ~ mantissa * 2^-shift, the mantissa in 2.30 (about [2^30, 2^31]).
struct InverseSqrt {
  std::uint64_t mantissa;
  int shift;
};

// x = z 4^j with z in [2^30, 2^32) (w = z / 2^32 in [0.25, 1)): 1/sqrt(x) is
// 2^(-16-j) / sqrt(w); the table's 1/sqrt(w), refined by one Newton step
// y (3 - w y^2) / 2, has a relative error under 2e-5. x >= 1.
InverseSqrt inverse_sqrt(std::uint64_t x) {
  const int j = (int(std::bit_width(x)) - 31) >> 1;  // floor
  const std::uint64_t z = j >= 0 ? x >> (2 * j) : x << (-2 * j);
  const std::uint64_t y = inverse_sqrt_table[(z >> 24) - 64];
  const std::uint64_t y2 = (y * y) >> 30;  // 1/w, 2.30
  const std::int64_t wy2 = std::int64_t((y2 * z) >> 32);
  const std::uint64_t refined = std::uint64_t((std::int64_t(y) * ((std::int64_t(3) << 30) - wy2)) >> 31);
  return {refined, 46 + j};
}

std::int64_t rounded_shift(std::int64_t v, int shift) { return (v + (std::int64_t(1) << (shift - 1))) >> shift; }

std::int64_t dot(const IVec3& a, const IVec3& b) { return (a.x * b.x + a.y * b.y + a.z * b.z) >> 16; }
IVec3 operator+(const IVec3& a, const IVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
IVec3 operator-(const IVec3& a, const IVec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
IVec3 operator-(const IVec3& a) { return {-a.x, -a.y, -a.z}; }
// c (16.16) times f (16.16), 16.16.
IVec3 scaled(const IVec3& c, std::int64_t f) { return {(c.x * f) >> 16, (c.y * f) >> 16, (c.z * f) >> 16}; }

IVec3 to_ivec(const rvec3& v) { return {to_q16(v.x), to_q16(v.y), to_q16(v.z)}; }

std::int64_t magnitude(std::int64_t v) { return v < 0 ? -v : v; }

// The highlight factor (n.h)^s of a light from unit direction l, viewer at v.
std::int64_t highlight(const PixelLighting& pl, const IVec3& n, const IVec3& l, const IVec3& v) {
  const std::int64_t nh = dot(n, unit_vector(l + v));
  return specular_power(std::int32_t(std::clamp<std::int64_t>(nh, 0, one)), pl.shininess);
}

// What the lights give a pixel: diffuse light and the highlight, 16.16 linear.
struct Received {
  IVec3 diffuse;
  IVec3 specular;
};

void add_directional(const PixelLighting& pl, const IVec3& n, const IVec3& v, Received& r) {
  for (std::uint32_t i = 0; i < pl.directional_count; ++i) {
    const PixelDirectional& d = pl.directional[i];
    const std::int64_t lambert = dot(n, d.direction);
    if (lambert <= 0) continue;
    r.diffuse = r.diffuse + scaled(d.color, lambert);
    if (pl.has_specular) r.specular = r.specular + scaled(d.color, highlight(pl, n, d.direction, v));
  }
}

// The window (1 - (d / range)^4) for d < range, 16.16.
std::int64_t range_window(const PixelLocal& light, std::int64_t d) {
  const std::int64_t r = std::int64_t((std::uint64_t(d) * light.inverse_range) >> 32);
  const std::int64_t r2 = (r * r) >> 16;
  return one - ((r2 * r2) >> 16);
}

// The cone factor clamp((cos - outer) * scale, 0, 1)^2, 16.16.
std::int64_t cone_factor(const PixelLocal& light, const IVec3& l) {
  const std::int64_t t =
      std::clamp<std::int64_t>(((dot(light.toward, l) - light.cone_outer) * light.cone_scale) >> 16, 0, one);
  return (t * t) >> 16;
}

// One point or spot light, as vertex_stage.cpp's local_light_color and local_highlight.
void add_local(const PixelLighting& pl, const PixelLocal& light, const IVec3& p, const IVec3& n, const IVec3& v,
               Received& r) {
  const IVec3 to_light = light.position - p;
  constexpr std::int64_t reach = std::int64_t(1) << 31;  // 32768 view units
  if (magnitude(to_light.x) >= reach || magnitude(to_light.y) >= reach || magnitude(to_light.z) >= reach) return;
  const std::uint64_t len2 = std::uint64_t(to_light.x * to_light.x) + std::uint64_t(to_light.y * to_light.y) +
                             std::uint64_t(to_light.z * to_light.z);  // 32.32 view units^2
  if (len2 == 0) return;                                              // at the light: no direction to light from
  const InverseSqrt inv = inverse_sqrt(len2);
  const IVec3 l{rounded_shift(to_light.x * std::int64_t(inv.mantissa), inv.shift - 16),
                rounded_shift(to_light.y * std::int64_t(inv.mantissa), inv.shift - 16),
                rounded_shift(to_light.z * std::int64_t(inv.mantissa), inv.shift - 16)};
  const std::int64_t lambert = dot(n, l);
  if (lambert <= 0) return;
  // 1/d in 8.24, at most 16 (d at least 1/16); d itself in 16.16.
  constexpr std::uint64_t max_inverse = std::uint64_t(16) << 24;
  const std::uint64_t inverse_d =
      inv.shift >= 40 ? std::min(inv.mantissa >> (inv.shift - 40), max_inverse) : max_inverse;
  const int k = std::max(0, int(std::bit_width(len2)) - 32);
  constexpr std::int64_t min_d = one / 16;  // vertex_stage.h's min_light_distance
  const std::int64_t d = std::max(std::int64_t(((len2 >> k) * inv.mantissa) >> (inv.shift - k)), min_d);
  std::int64_t factor = lambert;
  std::int64_t shaped = one;  // window and cone, for the highlight
  if (light.windowed) {
    if (d >= light.range) return;
    const std::int64_t window = range_window(light, d);
    factor = (factor * window) >> 16;
    shaped = window;
  }
  if (light.spot) {
    const std::int64_t cone = cone_factor(light, l);
    factor = (factor * cone) >> 16;
    shaped = (shaped * cone) >> 16;
  }
  if (shaped <= 0) return;
  // (colour / d) / d, so that no step holds 1/d^2 alone.
  const auto falloff = [&](std::int64_t c) {
    const std::uint64_t positive = std::uint64_t(std::max<std::int64_t>(c, 0));
    const std::int64_t over_d = std::min<std::int64_t>(std::int64_t((positive * inverse_d) >> 24), reach);
    return std::int64_t((std::uint64_t(over_d) * inverse_d) >> 24);
  };
  const IVec3 arriving{falloff(light.color.x), falloff(light.color.y), falloff(light.color.z)};
  r.diffuse = r.diffuse + scaled(arriving, factor);
  if (pl.has_specular) r.specular = r.specular + scaled(arriving, (shaped * highlight(pl, n, l, v)) >> 16);
}

std::int64_t clamp_one(std::int64_t v) { return std::clamp<std::int64_t>(v, 0, one); }

// c x clamp(diffuse) + specular x highlight + emissive, clamped: 16.16 in 0..255.
std::int64_t finish(std::int64_t c, std::int64_t diffuse, std::int64_t specular_255, std::int64_t highlight_sum,
                    std::int64_t emissive_255) {
  // The specular colour is at most 1 (prepare_draw), so this cap saturates anyway.
  const std::int64_t h = std::min<std::int64_t>(highlight_sum, std::int64_t(1) << 38);
  const std::int64_t lit = ((c * clamp_one(diffuse)) >> 16) + ((specular_255 * h) >> 16) + emissive_255;
  return std::clamp<std::int64_t>(lit, 0, full_channel);
}

}  // namespace

#if FACET_FIXED_POINT
std::int32_t to_q16(real v) { return v.raw(); }
real from_q16(std::int32_t v) { return real::from_raw(v); }
#else
// NaN (which std::clamp passes through) is 0, so that the conversion is defined.
std::int32_t to_q16(real v) {
  if (!(v == v)) return 0;
  return std::int32_t(std::floor(std::clamp(v, -32767.0f, 32767.0f) * 65536.0f + 0.5f));
}
real from_q16(std::int32_t v) { return real(v) * (1.0f / 65536.0f); }
#endif

IVec3 unit_vector(IVec3 v) {
  const std::int64_t m = std::max({magnitude(v.x), magnitude(v.y), magnitude(v.z)});
  if (m == 0) return {};
  // The largest component to 24 bits: the squared length is then below 3 x 2^48.
  const int shift = int(std::bit_width(std::uint64_t(m))) - 24;
  if (shift > 0) {
    v = {v.x >> shift, v.y >> shift, v.z >> shift};
  } else {
    v = {v.x << -shift, v.y << -shift, v.z << -shift};
  }
  const InverseSqrt inv = inverse_sqrt(std::uint64_t(v.x * v.x + v.y * v.y + v.z * v.z));
  const std::int64_t mantissa = std::int64_t(inv.mantissa);
  return {rounded_shift(v.x * mantissa, inv.shift - 16), rounded_shift(v.y * mantissa, inv.shift - 16),
          rounded_shift(v.z * mantissa, inv.shift - 16)};
}

PixelLighting prepare_pixel_lighting(const FrameLights& lights, const DrawTransform& t, bool two_sided, bool mirrored) {
  PixelLighting pl;
  pl.ambient = to_ivec(lights.ambient);
  for (std::uint32_t i = 0; i < lights.directional_count; ++i)
    pl.directional[pl.directional_count++] = {to_ivec(lights.direction[i]), to_ivec(lights.color[i])};
  for (std::uint32_t i = 0; i < lights.local_count; ++i) {
    const LocalLight& l = lights.local[i];
    PixelLocal& out = pl.local[pl.local_count++];
    out.position = to_ivec(l.position);
    out.color = to_ivec(l.color);
    out.range = std::max<std::int64_t>(to_q16(l.range), 1);
    out.windowed = l.windowed;
    out.inverse_range = (std::uint64_t(1) << 48) / std::uint64_t(out.range);
    out.spot = l.spot;
    out.toward = to_ivec(l.toward);
    out.cone_outer = to_q16(l.cone_outer);
    out.cone_scale = to_q16(l.cone_scale);
  }
  const IVec3 emissive = to_ivec(t.emissive), specular = to_ivec(t.specular);
  pl.emissive = {emissive.x * 255, emissive.y * 255, emissive.z * 255};
  pl.specular = {specular.x * 255, specular.y * 255, specular.z * 255};
  pl.shininess = t.shininess;
  pl.has_specular = t.has_specular;
  pl.two_sided = two_sided;
  pl.mirrored = mirrored;
  return pl;
}

void light_pixel(const PixelLighting& pl, bool back, std::int64_t varyings[max_varyings]) {
  IVec3 n = unit_vector({varyings[varying_nx], varyings[varying_ny], varyings[varying_nz]});
  if (back) n = -n;
  const IVec3 p{varyings[varying_px], varyings[varying_py], varyings[varying_pz]};
  const IVec3 v = pl.has_specular ? unit_vector(-p) : IVec3{};
  Received r{pl.ambient, {}};
  add_directional(pl, n, v, r);
  for (std::uint32_t i = 0; i < pl.local_count; ++i) add_local(pl, pl.local[i], p, n, v, r);
  varyings[varying_r] = finish(varyings[varying_r], r.diffuse.x, pl.specular.x, r.specular.x, pl.emissive.x);
  varyings[varying_g] = finish(varyings[varying_g], r.diffuse.y, pl.specular.y, r.specular.y, pl.emissive.y);
  varyings[varying_b] = finish(varyings[varying_b], r.diffuse.z, pl.specular.z, r.specular.z, pl.emissive.z);
}

}  // namespace facet::soft
