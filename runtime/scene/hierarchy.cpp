#include "runtime/scene/hierarchy.h"

#include <glm/gtc/quaternion.hpp>
#include <string>

#include "runtime/core/check.h"

namespace facet {
namespace {

Error hierarchy_error(std::string message) { return make_error(ErrorCode::bad_format, std::move(message)); }

// Sets every child's parent; refuses children that are not nodes and second parents.
Status link_parents(Scene& scene) {
  const auto count = static_cast<std::uint32_t>(scene.nodes.size());
  for (SceneNode& node : scene.nodes) node.parent = scene_no_index;
  for (std::uint32_t i = 0; i < count; ++i) {
    for (const std::uint32_t child : scene.nodes[i].children) {
      if (child >= count)
        return hierarchy_error("node " + std::to_string(i) + ": child " + std::to_string(child) + " is not a node");
      SceneNode& c = scene.nodes[child];
      if (c.parent != scene_no_index)
        return hierarchy_error("node " + std::to_string(child) + " has two parents (nodes " + std::to_string(c.parent) +
                               " and " + std::to_string(i) + ")");
      c.parent = i;
    }
  }
  return {};
}

// Breadth first from the parentless nodes: each node is appended after its parent.
void fill_update_order(Scene& scene) {
  scene.update_order.clear();
  scene.update_order.reserve(scene.nodes.size());
  for (std::uint32_t i = 0; i < scene.nodes.size(); ++i)
    if (scene.nodes[i].parent == scene_no_index) scene.update_order.push_back(i);
  for (std::size_t k = 0; k < scene.update_order.size(); ++k)
    for (const std::uint32_t child : scene.nodes[scene.update_order[k]].children) scene.update_order.push_back(child);
}

// With one parent per node, a node no root reaches lies on a cycle or below one;
// n steps up from it land on the cycle. Names the cycle's lowest node, so the
// message does not depend on where the search started.
std::uint32_t lowest_node_on_a_cycle(const Scene& scene) {
  std::vector<bool> reached(scene.nodes.size(), false);
  for (const std::uint32_t i : scene.update_order) reached[i] = true;
  std::uint32_t node = 0;
  while (reached[node]) ++node;
  for (std::size_t step = 0; step < scene.nodes.size(); ++step) node = scene.nodes[node].parent;
  std::uint32_t lowest = node;
  for (std::uint32_t n = scene.nodes[node].parent; n != node; n = scene.nodes[n].parent)
    if (n < lowest) lowest = n;
  return lowest;
}

}  // namespace

Status link_node_hierarchy(Scene& scene) {
  scene.world_transforms_dirty = true;
  scene.update_order.clear();
  if (Status s = link_parents(scene); !s) return s;
  fill_update_order(scene);
  if (scene.update_order.size() == scene.nodes.size()) return {};
  const std::uint32_t node = lowest_node_on_a_cycle(scene);
  scene.update_order.clear();
  return hierarchy_error("node " + std::to_string(node) + " is its own ancestor (a cycle in the node hierarchy)");
}

glm::mat4 local_matrix(const SceneNode& node) {
  if (node.use_matrix) return node.matrix;
  glm::mat4 m = glm::mat4_cast(node.rotation);  // only + - * on the quaternion's components
  for (int column = 0; column < 3; ++column) m[column] *= node.scale[column];
  m[3] = glm::vec4(node.translation, 1.0f);
  return m;
}

void update_world_transforms(Scene& scene) {
  if (!scene.world_transforms_dirty) return;
  FACET_CHECK(scene.update_order.size() == scene.nodes.size(),
              "update_world_transforms: the hierarchy is not linked (link_node_hierarchy)");
  for (const std::uint32_t i : scene.update_order) {
    SceneNode& node = scene.nodes[i];
    const glm::mat4 local = local_matrix(node);
    node.world = node.parent == scene_no_index ? local : scene.nodes[node.parent].world * local;
  }
  scene.world_transforms_dirty = false;
}

}  // namespace facet
