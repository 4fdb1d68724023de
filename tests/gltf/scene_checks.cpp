#include "tests/gltf/scene_checks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/assets/validate_scene.h"

namespace facet::test {
namespace {

bool lit(const Scene& scene, const ScenePrimitive& p) {
  return p.material == scene_no_index || !scene.materials[p.material].unlit;
}

// Skinned vertices: 4 joints and 4 weights each, the weights summing to 1 and
// their joints below joint_count; morph displacements one xyz a vertex.
void expect_deformation_invariants(const MeshData& d) {
  const std::size_t vertices = d.vertex_count();
  EXPECT_TRUE(d.joints.empty() || d.joints.size() == 4 * vertices) << d.joints.size();
  EXPECT_EQ(d.weights.size(), d.joints.size());
  for (std::size_t v = 0; v < d.weights.size() / 4; ++v) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < 4; ++k) {
      sum += d.weights[4 * v + k];
      EXPECT_GE(d.weights[4 * v + k], 0.0f);
      if (d.weights[4 * v + k] > 0.0f) {
        ASSERT_LT(d.joints[4 * v + k], d.joint_count) << "vertex " << v;
      }
    }
    ASSERT_NEAR(sum, 1.0f, 1e-5f) << "vertex " << v;
  }
  for (const MorphTargetData& t : d.morph_targets) {
    EXPECT_TRUE(t.positions.empty() || t.positions.size() == 3 * vertices) << t.positions.size();
    EXPECT_TRUE(t.normals.empty() || t.normals.size() == 3 * vertices) << t.normals.size();
  }
}

void expect_primitive_invariants(const Scene& scene, const ScenePrimitive& p) {
  const MeshData& d = p.data;
  const std::uint32_t vertices = d.vertex_count();
  ASSERT_EQ(d.positions.size() % 3, 0u);
  EXPECT_GT(vertices, 0u) << "a primitive with nothing to draw is left out";
  EXPECT_TRUE(d.indices16.empty() || d.indices32.empty()) << "at most one index array";
  for (std::size_t i = 0; i < d.indices16.size(); ++i) ASSERT_LT(d.indices16[i], vertices) << "indices16[" << i << "]";
  for (std::size_t i = 0; i < d.indices32.size(); ++i) ASSERT_LT(d.indices32[i], vertices) << "indices32[" << i << "]";
  const std::uint32_t per_element = d.topology == PrimitiveTopology::triangles ? 3
                                    : d.topology == PrimitiveTopology::lines   ? 2
                                                                               : 1;
  EXPECT_EQ(d.element_count() % per_element, 0u);
  EXPECT_GT(d.element_count(), 0u);
  EXPECT_TRUE(d.normals.empty() || d.normals.size() == d.positions.size()) << d.normals.size();
  EXPECT_TRUE(d.colors.empty() || d.colors.size() == std::size_t(vertices) * 4) << d.colors.size();
  EXPECT_TRUE(d.texcoords.empty() || d.texcoords.size() == std::size_t(vertices) * 2) << d.texcoords.size();
  const bool needs_normals = d.topology == PrimitiveTopology::triangles && lit(scene, p);
  EXPECT_TRUE(!needs_normals || d.normals.size() == d.positions.size())
      << "a lit triangle mesh needs normals (flat ones if the file has none)";
  for (float v : d.positions) ASSERT_TRUE(std::isfinite(v));
  for (std::uint32_t v = 0; v < vertices; ++v)
    for (int axis = 0; axis < 3; ++axis) {
      const float x = d.positions[3 * v + std::size_t(axis)];
      ASSERT_GE(x, p.bounds.min[axis]) << "vertex " << v << " axis " << axis << " below the bounds";
      ASSERT_LE(x, p.bounds.max[axis]) << "vertex " << v << " axis " << axis << " above the bounds";
    }
  expect_deformation_invariants(d);
}

// The bytes the scene's arrays hold, counted here independently of the loader.
SceneMemory counted_memory(const Scene& scene) {
  SceneMemory m;
  for (const SceneMesh& mesh : scene.meshes)
    for (const ScenePrimitive& p : mesh.primitives) {
      const MeshData& d = p.data;
      m.vertex_bytes += sizeof(float) * (d.positions.size() + d.normals.size() + d.colors.size() + d.texcoords.size() +
                                         d.weights.size());
      m.vertex_bytes += sizeof(std::uint16_t) * d.joints.size();
      for (const MorphTargetData& t : d.morph_targets)
        m.vertex_bytes += sizeof(float) * (t.positions.size() + t.normals.size());
      m.index_bytes += sizeof(std::uint16_t) * d.indices16.size() + sizeof(std::uint32_t) * d.indices32.size();
    }
  for (const SceneImage& image : scene.images) m.texture_bytes += image.pixels.size();
  for (const AnimationClip& clip : scene.animations)
    for (const AnimationSampler& s : clip.samplers)
      m.animation_bytes += sizeof(Ticks) * s.times.size() + sizeof(float) * s.values.size();
  for (const SceneSkin& skin : scene.skins) m.animation_bytes += sizeof(glm::mat4) * skin.inverse_bind_matrices.size();
  return m;
}

}  // namespace

void expect_scene_invariants(const LoadedScene& loaded) {
  const Scene& scene = loaded.scene;
  const Status valid = validate_scene(scene);
  EXPECT_TRUE(valid.ok()) << valid.message();
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    for (std::size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
      SCOPED_TRACE("mesh " + std::to_string(m) + " primitive " + std::to_string(p));
      expect_primitive_invariants(scene, scene.meshes[m].primitives[p]);
    }
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const SceneImage& image = scene.images[i];
    EXPECT_EQ(image.pixels.size(), std::size_t(image.width) * image.height * texel_bytes(image.format))
        << "image " << i;
  }
  for (std::size_t n = 0; n < scene.nodes.size(); ++n)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(scene.nodes[n].world[c][r])) << "node " << n << " world";
  const SceneMemory counted = counted_memory(scene);
  EXPECT_EQ(loaded.memory.vertex_bytes, counted.vertex_bytes);
  EXPECT_EQ(loaded.memory.index_bytes, counted.index_bytes);
  EXPECT_EQ(loaded.memory.texture_bytes, counted.texture_bytes);
  EXPECT_EQ(loaded.memory.animation_bytes, counted.animation_bytes);
  EXPECT_EQ(loaded.memory.total(),
            counted.vertex_bytes + counted.index_bytes + counted.texture_bytes + counted.animation_bytes);
  EXPECT_GT(loaded.peak_load_bytes, 0u);
}

}  // namespace facet::test
