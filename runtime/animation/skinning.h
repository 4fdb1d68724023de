// Joint matrices of a skin (glTF 2.0 "Skins", book 6.3 generalised to weighted
// joints): J_i = world(joints[i]) x inverse_bind_matrices[i], the matrices a
// skinned draw hands the backend (DrawDesc::joint_matrices) with model the
// identity, so that the skinned node's own transform is ignored as the spec
// requires. Computed in float from the scene's world transforms.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>

#include "runtime/scene/bounds.h"
#include "runtime/scene/scene.h"

namespace facet {

// Writes skin.joints.size() matrices to out. The world transforms must be up to date.
void compute_joint_matrices(const Scene& scene, const SceneSkin& skin, glm::mat4* out);

// World bounds of a skinned primitive: the union of its object-space bounds
// through each joint matrix. Conservative: every skinned vertex is a convex
// combination of its points through the joints.
Aabb skinned_bounds(const Aabb& bounds, const glm::mat4* joint_matrices, std::uint32_t joint_count);

}  // namespace facet
