// The node hierarchy: checking the parent/child links a loader or a program built,
// and computing world transforms once per change (not per draw). A node's world
// matrix is its parent's world matrix times its local matrix (book 6.2.4's
// "follow"); a node that is its own ancestor would recurse for ever, so cycles are
// refused when the hierarchy is linked, before anything walks it.
#pragma once

#include <glm/mat4x4.hpp>

#include "runtime/core/error.h"
#include "runtime/scene/scene.h"

namespace facet {

// Checks every node's children and fills SceneNode::parent and
// Scene::update_order (parents before children). bad_format, with a message naming
// the node, for a child index that is not a node, a node with two parents, or a
// cycle. Marks the world transforms dirty.
Status link_node_hierarchy(Scene& scene);

// T * R * S (glTF's order: scale first), or the node's matrix when use_matrix.
glm::mat4 local_matrix(const SceneNode& node);

// Recomputes every SceneNode::world when Scene::world_transforms_dirty, then clears
// the flag; does nothing otherwise. Needs a linked hierarchy (FACET_CHECK).
// Allocates nothing.
void update_world_transforms(Scene& scene);

}  // namespace facet
