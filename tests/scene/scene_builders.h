// Small hand-built scenes for the scene and front-end tests: unit boxes (cube of
// half extent 0.5, bounds [-0.5, 0.5]^3) placed by node translations.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <initializer_list>

#include "runtime/assets/primitives.h"
#include "runtime/scene/scene.h"

namespace facet::test {

inline ScenePrimitive box_primitive(std::uint32_t material = scene_no_index) {
  ScenePrimitive primitive;
  primitive.data = cube(0.5f);
  primitive.material = material;
  primitive.bounds = aabb_of_points(primitive.data.positions.data(), primitive.data.vertex_count());
  return primitive;
}

inline std::uint32_t add_mesh(Scene& scene, std::initializer_list<std::uint32_t> primitive_materials) {
  SceneMesh mesh;
  for (const std::uint32_t material : primitive_materials) mesh.primitives.push_back(box_primitive(material));
  scene.meshes.push_back(std::move(mesh));
  return static_cast<std::uint32_t>(scene.meshes.size() - 1);
}

inline std::uint32_t add_material(Scene& scene, AlphaMode mode) {
  SceneMaterial material;
  material.alpha_mode = mode;
  scene.materials.push_back(material);
  return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

inline std::uint32_t add_node(Scene& scene, glm::vec3 translation, std::uint32_t mesh = scene_no_index) {
  SceneNode node;
  node.translation = translation;
  node.mesh = mesh;
  scene.nodes.push_back(node);
  return static_cast<std::uint32_t>(scene.nodes.size() - 1);
}

}  // namespace facet::test
