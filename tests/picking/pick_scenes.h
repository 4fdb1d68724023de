// Hand-placed scenes for the picking tests: triangles with known answers, on
// nodes the tests move, and cameras built as camera.h builds glTF's.
#pragma once

#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <initializer_list>
#include <vector>

#include "runtime/scene/hierarchy.h"
#include "runtime/scene/scene.h"

namespace facet::test {

// A primitive of unindexed triangles, three xyz corners each.
inline ScenePrimitive triangles(std::initializer_list<glm::vec3> corners, std::uint32_t material = scene_no_index) {
  ScenePrimitive p;
  for (const glm::vec3& c : corners) p.data.positions.insert(p.data.positions.end(), {c.x, c.y, c.z});
  p.material = material;
  p.bounds = aabb_of_points(p.data.positions.data(), p.data.vertex_count());
  return p;
}

inline std::uint32_t add_material(Scene& scene, bool double_sided) {
  SceneMaterial m;
  m.double_sided = double_sided;
  scene.materials.push_back(m);
  return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

// A node with a one-primitive mesh, a root of scene 0 (made on first use).
inline std::uint32_t add_mesh_node(Scene& scene, ScenePrimitive primitive, glm::vec3 translation = {0, 0, 0}) {
  SceneMesh mesh;
  mesh.primitives.push_back(std::move(primitive));
  scene.meshes.push_back(std::move(mesh));
  SceneNode node;
  node.name = "node" + std::to_string(scene.nodes.size());
  node.mesh = static_cast<std::uint32_t>(scene.meshes.size() - 1);
  node.translation = translation;
  scene.nodes.push_back(node);
  if (scene.scenes.empty()) scene.scenes.emplace_back();
  scene.scenes[0].nodes.push_back(static_cast<std::uint32_t>(scene.nodes.size() - 1));
  return static_cast<std::uint32_t>(scene.nodes.size() - 1);
}

inline void finish(Scene& scene) {
  FACET_CHECK(link_node_hierarchy(scene).ok(), "test scene links");
  update_world_transforms(scene);
}

// A perspective camera at `eye` looking at `target`, y up; infinite when zfar is 0.
inline CameraDesc perspective_camera(glm::vec3 eye, glm::vec3 target, float yfov = 0.8f, float aspect = 1.0f,
                                     float znear = 0.1f, float zfar = 0.0f) {
  CameraDesc c;
  c.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  c.projection =
      zfar == 0.0f ? glm::infinitePerspective(yfov, aspect, znear) : glm::perspective(yfov, aspect, znear, zfar);
  return c;
}

inline CameraDesc orthographic_camera(glm::vec3 eye, glm::vec3 target, float xmag, float ymag, float znear,
                                      float zfar) {
  CameraDesc c;
  c.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  c.projection = glm::ortho(-xmag, xmag, -ymag, ymag, znear, zfar);
  return c;
}

}  // namespace facet::test
