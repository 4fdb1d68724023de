// Building clips from code (book 6.1's keyframes, set by the program instead of
// a file): the keys of a node's translation, rotation, scale or morph weights,
// given in seconds, become an AnimationClip that plays, blends and validates as
// a loaded one does.
//
// cubic_spline keys get Catmull-Rom tangents (book 2.16, non-uniform keys: the
// slope between the neighbouring keys), with the book 6.2.1 phantom end points
// P(-1) = P0 - (P1 - P0) and, per its erratum, P(n) = P(n-1) + (P(n-1) - P(n-2)):
// the end tangents are the slopes of the end intervals.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/scene/animation_clip.h"

namespace facet {

struct Vec3Key {
  double seconds = 0;
  glm::vec3 value{0.0f};
};
struct RotationKey {
  double seconds = 0;
  glm::quat value{1, 0, 0, 0};
};
struct WeightsKey {
  double seconds = 0;
  std::vector<float> weights;  // one a morph target, the same count every key
};

class ClipBuilder {
 public:
  explicit ClipBuilder(std::string name = {}) { clip_.name = std::move(name); }

  ClipBuilder& translation(std::uint32_t node, std::span<const Vec3Key> keys, Interpolation i = Interpolation::linear);
  ClipBuilder& rotation(std::uint32_t node, std::span<const RotationKey> keys, Interpolation i = Interpolation::linear);
  ClipBuilder& scale(std::uint32_t node, std::span<const Vec3Key> keys, Interpolation i = Interpolation::linear);
  ClipBuilder& weights(std::uint32_t node, std::span<const WeightsKey> keys, Interpolation i = Interpolation::linear);

  // The clip, or bad_format naming the track: no keys, times not increasing
  // once rounded to ticks, weights keys of different sizes. Check it against a
  // scene with validate_clip (pose.h).
  Result<AnimationClip> build() const;

 private:
  void add(std::uint32_t node, AnimationPath path, std::vector<double> seconds, std::vector<float> values,
           std::uint32_t components, Interpolation interpolation);

  AnimationClip clip_;
  std::string error_;  // the first problem a track had
};

}  // namespace facet
