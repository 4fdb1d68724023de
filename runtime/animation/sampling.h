// Sampling a keyframe track at a time (glTF 2.0 Appendix C, book 2.13-2.16 and
// 2.18.7), in float with facet's own trig, so that a pose at a time is the same
// bits on every CPU and in both facet::real builds.
//
// Before the first key a sampler holds the first key's value, after the last
// the last's. Between keys k and k+1, u = (t - t_k) / (t_k+1 - t_k) in float:
// - step: key k's value;
// - linear: lerp; rotations slerp (slerp below), the shorter way round;
// - cubic_spline: Hermite, with the tangents times the key interval in seconds
//   (the spec's "b_k * (t_k+1 - t_k)"); rotations normalized afterwards.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>

#include "runtime/scene/animation_clip.h"

namespace facet {

// Writes the sampler's `components` floats at time t into out: x y z w for a
// rotation (path rotation: slerped, unit length), else as the keys hold them.
// cursor (may be null): the key interval of the last call, kept by the caller
// to make the next search O(1) when time moves forwards.
void sample(const AnimationSampler& sampler, AnimationPath path, Ticks t, float* out, std::uint32_t* cursor = nullptr);

// Unit-quaternion slerp (book 2.18.7 with its errata fixed): the dot product is
// clamped to [-1, 1] and, where negative, b negated so that the rotation takes
// the shorter arc; nearly equal quaternions (angle below 1e-3 rad) lerp and
// normalize. Opposite quaternions (q and -q are the same rotation) give a.
glm::quat slerp(const glm::quat& a, const glm::quat& b, float u);

// The key interval a time falls in: the last k with times[k] <= t (0 before the
// first key), found by binary search from `hint` outwards, so playing forwards
// costs O(1) a sample.
std::uint32_t find_key(const AnimationSampler& sampler, Ticks t, std::uint32_t hint = 0);

}  // namespace facet
