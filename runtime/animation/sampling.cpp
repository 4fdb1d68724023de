// Keyframe sampling (see sampling.h): key search, then one of the spec's three
// interpolations between the two keys around the time.
#include "runtime/animation/sampling.h"

#include <algorithm>
#include <cmath>

#include "runtime/math/trig.h"

namespace facet {
namespace {

// Below this angle between two rotations, slerp's sin(theta) loses its bits
// and the lerp is as good (cos 1e-3 = 1 - 5e-7).
constexpr float slerp_lerp_cos = 0.9999995f;

glm::quat normalized(const glm::quat& q) {
  const float length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(length > 0.0f)) return glm::quat(1, 0, 0, 0);
  return glm::quat(q.w / length, q.x / length, q.y / length, q.z / length);
}

glm::quat quat_at(const float* v) { return glm::quat(v[3], v[0], v[1], v[2]); }  // glTF stores x y z w

void store(const glm::quat& q, float* out) {
  out[0] = q.x;
  out[1] = q.y;
  out[2] = q.z;
  out[3] = q.w;
}

// Values of key k: cubic splines keep (in-tangent, value, out-tangent) a key.
const float* key_value(const AnimationSampler& s, std::uint32_t k) {
  const std::uint32_t c = s.components;
  return s.interpolation == Interpolation::cubic_spline ? &s.values[std::size_t(3 * k + 1) * c]
                                                        : &s.values[std::size_t(k) * c];
}

void copy_key(const AnimationSampler& s, AnimationPath path, std::uint32_t k, float* out) {
  const float* v = key_value(s, k);
  if (path == AnimationPath::rotation) {
    store(normalized(quat_at(v)), out);
    return;
  }
  std::copy(v, v + s.components, out);
}

// glTF Appendix C's cubic Hermite spline between keys k and k+1, the tangents
// (units per second) scaled by the interval td in seconds (book 2.16's Hermite
// basis).
void hermite(const AnimationSampler& s, std::uint32_t k, float u, float td, float* out) {
  const std::uint32_t c = s.components;
  const float* v0 = &s.values[std::size_t(3 * k + 1) * c];
  const float* b0 = &s.values[std::size_t(3 * k + 2) * c];
  const float* a1 = &s.values[std::size_t(3 * (k + 1)) * c];
  const float* v1 = &s.values[std::size_t(3 * (k + 1) + 1) * c];
  const float u2 = u * u, u3 = u2 * u;
  const float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  for (std::uint32_t i = 0; i < c; ++i) out[i] = h00 * v0[i] + h10 * td * b0[i] + h01 * v1[i] + h11 * td * a1[i];
}

}  // namespace

glm::quat slerp(const glm::quat& a, const glm::quat& b_in, float u) {
  glm::quat b = b_in;
  float d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  if (d < 0.0f) {  // the shorter arc: -b is the same rotation as b (book 2.18.7 erratum)
    b = glm::quat(-b.w, -b.x, -b.y, -b.z);
    d = -d;
  }
  d = std::min(d, 1.0f);
  float wa = 1.0f - u, wb = u;
  if (d < slerp_lerp_cos) {
    const float theta = math::acos(d);
    const float s = math::sin(theta);
    wa = math::sin((1.0f - u) * theta) / s;
    wb = math::sin(u * theta) / s;
  }
  return normalized(glm::quat(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z));
}

std::uint32_t find_key(const AnimationSampler& s, Ticks t, std::uint32_t hint) {
  const std::uint32_t n = s.key_count();
  if (n == 0 || t <= s.times[0]) return 0;
  if (t >= s.times[n - 1]) return n - 1;
  // Forwards playing finds the time in the interval of the last sample or the next.
  for (std::uint32_t k = hint; k < n - 1 && k <= hint + 1; ++k)
    if (s.times[k] <= t && t < s.times[k + 1]) return k;
  return std::uint32_t(std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin()) - 1;
}

void sample(const AnimationSampler& s, AnimationPath path, Ticks t, float* out, std::uint32_t* cursor) {
  const std::uint32_t k = find_key(s, t, cursor ? *cursor : 0);
  if (cursor) *cursor = k;
  const std::uint32_t n = s.key_count();
  // Clamped before the first key and after the last; step holds key k.
  if (k + 1 >= n || t <= s.times[0] || s.interpolation == Interpolation::step) {
    copy_key(s, path, k, out);
    return;
  }
  const Ticks span = s.times[k + 1] - s.times[k];
  const float u = float(t - s.times[k]) / float(span);
  if (s.interpolation == Interpolation::cubic_spline) {
    hermite(s, k, u, float(seconds_from_ticks(span)), out);
    if (path == AnimationPath::rotation) store(normalized(quat_at(out)), out);
    return;
  }
  if (path == AnimationPath::rotation) {
    // Keys a little off unit length (rounded in the file, normalized integers)
    // are normalized first, as slerp needs.
    store(slerp(normalized(quat_at(key_value(s, k))), normalized(quat_at(key_value(s, k + 1))), u), out);
    return;
  }
  const float* v0 = key_value(s, k);
  const float* v1 = key_value(s, k + 1);
  for (std::uint32_t i = 0; i < s.components; ++i) out[i] = v0[i] + u * (v1[i] - v0[i]);
}

}  // namespace facet
