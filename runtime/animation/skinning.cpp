// Joint matrices and skinned bounds (see skinning.h).
#include "runtime/animation/skinning.h"

#include <algorithm>

namespace facet {

void compute_joint_matrices(const Scene& scene, const SceneSkin& skin, glm::mat4* out) {
  for (std::size_t i = 0; i < skin.joints.size(); ++i)
    out[i] = scene.nodes[skin.joints[i]].world * skin.inverse_bind_matrices[i];
}

Aabb skinned_bounds(const Aabb& bounds, const glm::mat4* joint_matrices, std::uint32_t joint_count) {
  Aabb out = transform_aabb(bounds, joint_matrices[0]);
  for (std::uint32_t i = 1; i < joint_count; ++i) {
    const Aabb b = transform_aabb(bounds, joint_matrices[i]);
    out.min = glm::min(out.min, b.min);
    out.max = glm::max(out.max, b.max);
  }
  return out;
}

}  // namespace facet
