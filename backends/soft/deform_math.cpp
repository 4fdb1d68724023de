#include "backends/soft/deform_math.h"

#include <algorithm>
#include <cmath>

namespace facet::soft {

#if FACET_FIXED_POINT

// Each weight is converted as create_mesh keeps it, and their raw sum must
// stay below 2^31 (deform_math.h blend_joints).
bool skin_weights_fit(const float* weights) {
  std::int64_t sum = 0;
  for (int i = 0; i < 4; ++i) sum += to_skin_weight(weights[i]);
  return weights[0] < 2.0f && weights[1] < 2.0f && weights[2] < 2.0f && weights[3] < 2.0f &&
         sum <= math::detail::raw_max;
}

SkinWeight to_skin_weight(float weight) { return math::detail::float_to_raw(weight, 30); }

// Clamped to +-16, so that a vertex's sum over max_morph_targets fits int64
// (deform_math.h morph).
MorphWeight to_morph_weight(float weight) {
  constexpr std::int32_t largest = std::int32_t{16} << 24;
  return std::clamp(math::detail::float_to_raw(weight, 24), -largest, largest);
}

namespace {

constexpr std::int32_t max_linear_raw = (std::int32_t{1} << 30) - 1;

// The most fractional bits f (at most 30, at least 16) with which every
// entry keeps a bit to spare below 2^31: largest < 2^(30 - f). Float setup,
// comparisons with powers of two only.
int linear_frac_bits(const glm::mat4* matrices, std::uint32_t count) {
  float largest = 0.0f;
  for (std::uint32_t j = 0; j < count; ++j)
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) largest = std::max(largest, std::fabs(matrices[j][c][r]));
  int f = 30;
  for (float limit = 1.0f; f > 16 && !(largest < limit); limit *= 2.0f) --f;
  return f;
}

}  // namespace

JointPalette convert_joints(const glm::mat4* matrices, std::uint32_t count, JointMatrix* out) {
  const int f = linear_frac_bits(matrices, count);
  for (std::uint32_t j = 0; j < count; ++j) {
    const glm::mat4& m = matrices[j];
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        out[j].linear[3 * c + r] = std::clamp(math::detail::float_to_raw(m[c][r], f), -max_linear_raw, max_linear_raw);
    for (int r = 0; r < 3; ++r) out[j].translation[r] = math::detail::float_to_raw(m[3][r], 16);
  }
  return {out, f};
}

#else

bool skin_weights_fit(const float*) { return true; }

SkinWeight to_skin_weight(float weight) { return weight; }

MorphWeight to_morph_weight(float weight) { return weight; }

JointPalette convert_joints(const glm::mat4* matrices, std::uint32_t count, JointMatrix* out) {
  for (std::uint32_t j = 0; j < count; ++j) {
    const glm::mat4& m = matrices[j];
    out[j] = {{glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])}, glm::vec3(m[3])};
  }
  return {out, 16};
}

#endif

}  // namespace facet::soft
