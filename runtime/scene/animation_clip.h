// Animation clips as plain data (glTF 2.0 "Animations", book 6.1-6.2): samplers
// of keyframes and the channels that aim them at a node's translation,
// rotation, scale or morph weights. The glTF loader fills them from a file;
// runtime/animation/clip_builder.h builds them from code. They are sampled by
// runtime/animation/sampling.h and played by runtime/animation/animation_player.h.
// They are scene data (Scene::animations), so they live with the scene model,
// below the animation code that reads them and the particle systems that count
// time in the same ticks.
//
// Time is integer ticks, ticks_per_second of them a second, so that the pose at
// a time is the same on every CPU: a key time or a playback time given in
// seconds is rounded once, by ticks_from_seconds, and everything after works on
// integers until the fraction between two keys.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace facet {

using Ticks = std::int64_t;

// 48,000 a second: 24, 25, 30, 50, 60 and 120 frames a second and whole
// milliseconds are all whole numbers of ticks.
inline constexpr Ticks ticks_per_second = 48000;

// Seconds to ticks: s x 48000 in double (exact for any float s), rounded to the
// nearest integer, halves away from zero. Saturates at +-2^62.
inline Ticks ticks_from_seconds(double seconds) {
  const double t = seconds * double(ticks_per_second);
  if (!(t == t)) return 0;
  if (t >= 4.611686018427388e18) return Ticks(1) << 62;
  if (t <= -4.611686018427388e18) return -(Ticks(1) << 62);
  return Ticks(std::llround(t));
}
inline double seconds_from_ticks(Ticks t) { return double(t) / double(ticks_per_second); }

enum class AnimationPath : std::uint8_t { translation = 0, rotation, scale, weights };

enum class Interpolation : std::uint8_t {
  step = 0,      // the value of the key at or before the time
  linear,        // lerp; rotations slerp along the shorter arc
  cubic_spline,  // Hermite, tangents scaled by the key interval (glTF Appendix C)
};

// One keyframe track. values holds `components` floats a key (3 translation or
// scale, 4 rotation as x y z w like glTF, one a morph target for weights); for
// cubic_spline three such groups a key, in-tangent, value, out-tangent.
// times are strictly increasing; at least one key.
struct AnimationSampler {
  std::vector<Ticks> times;
  std::vector<float> values;
  std::uint32_t components = 3;
  Interpolation interpolation = Interpolation::linear;

  std::uint32_t key_count() const { return std::uint32_t(times.size()); }
};

struct AnimationChannel {
  std::uint32_t node = 0;
  AnimationPath path = AnimationPath::translation;
  std::uint32_t sampler = 0;  // into AnimationClip::samplers
};

struct AnimationClip {
  std::string name;
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;
  Ticks start = 0;     // the earliest key of any sampler
  Ticks duration = 0;  // the latest key of any sampler (clips play from time 0, as glTF's do)
};

}  // namespace facet
