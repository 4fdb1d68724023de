// Particle systems through the render front end on the null backend: their
// quads are written before the frame, they are drawn after the opaque draws
// with depth test on and depth write off, culled by their bounds.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "backends/null/null_backend.h"
#include "runtime/assets/primitives.h"
#include "runtime/particles/scene_particles.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"
#include "tests/particles/particle_scenes.h"

namespace facet {
namespace {

// A cube in front of the camera, and two emitters: one beside it, one far away.
Scene particle_scene() {
  Scene scene;
  scene.meshes.push_back({"cube", {{cube(0.5f), scene_no_index, {}}}, {}});
  scene.meshes[0].primitives[0].bounds = {{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}};
  ParticleSystemDesc sparks = test::busy_system();
  sparks.render.blend = ParticleBlend::additive;
  scene.particle_emitters.push_back(sparks);
  scene.particle_emitters.push_back(test::busy_system(9));
  scene.nodes.resize(3);
  scene.nodes[0].name = "cube";
  scene.nodes[0].mesh = 0;
  scene.nodes[1].name = "near";
  scene.nodes[1].particle_emitter = 0;
  scene.nodes[1].translation = {1, 0, 0};
  scene.nodes[2].name = "far away";
  scene.nodes[2].particle_emitter = 1;
  scene.nodes[2].translation = {500, 0, 0};
  scene.scenes.push_back({"main", {0, 1, 2}});
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  return scene;
}

struct FrontEndParticles : ::testing::Test {
  Scene scene = particle_scene();
  SceneParticles particles = *SceneParticles::create(scene, 0);
  null::NullBackend backend;
  RenderFrontEnd front{backend};
  std::vector<std::uint8_t> pixels = std::vector<std::uint8_t>(64 * 64 * 4);
  RenderTarget target;
  FrameDesc frame;

  void SetUp() override {
    target.color = {pixels.data(), 64 * 4, 64, 64, PixelFormat::xrgb8888};
    target.viewport = {0, 0, 64, 64};
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 6), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(1.0f, 1.0f, 0.1f, 50.0f);
    ASSERT_TRUE(front.upload(scene, 0).ok());
    ASSERT_TRUE(front.upload_particles(particles).ok());
  }
};

TEST_F(FrontEndParticles, SystemsAreFoundInSceneOrder) {
  ASSERT_EQ(particles.systems().size(), 2u);
  EXPECT_EQ(particles.systems()[0].node, 1u);
  EXPECT_EQ(particles.systems()[1].node, 2u);
  EXPECT_STREQ(particles.systems()[1].system.desc().label, "busy");  // the desc's own label wins
}

TEST_F(FrontEndParticles, DrawnAfterOpaqueWithoutDepthWrites) {
  particles.advance_to(scene, ticks_from_seconds(0.5));
  ASSERT_TRUE(front.render(target, frame).ok());
  const auto& draws = backend.recorded_draws();
  ASSERT_EQ(draws.size(), 2u);  // the cube and the near system; the far one is culled
  EXPECT_EQ(front.stats().particle_systems_drawn, 1u);
  EXPECT_EQ(front.stats().particle_systems_culled, 1u);
  EXPECT_EQ(draws[0].mesh, front.primitive_mesh(0, 0));
  const MaterialDesc* m = backend.material_desc(draws[1].material);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->blend, BlendMode::additive);
  EXPECT_TRUE(m->depth_test);
  EXPECT_FALSE(m->depth_write);
  EXPECT_TRUE(m->unlit);
  EXPECT_EQ(m->cull, CullMode::none);
  const null::NullBackend::MeshInfo* mesh = backend.mesh_info(draws[1].mesh);
  ASSERT_NE(mesh, nullptr);
  EXPECT_TRUE(mesh->dynamic);
  EXPECT_EQ(mesh->updates, 1u);
  const std::uint32_t living = particles.systems()[0].system.pool().count;
  EXPECT_EQ(mesh->last_update_vertex_count, living * 4);
  EXPECT_EQ(draws[1].index_count, living * 6);
}

TEST_F(FrontEndParticles, EmptySystemsAreNotDrawn) {
  ASSERT_TRUE(front.render(target, frame).ok());  // time 0: no particle born yet
  EXPECT_EQ(backend.recorded_draws().size(), 1u);
  EXPECT_EQ(front.stats().particle_systems_drawn, 0u);
}

TEST_F(FrontEndParticles, EmitterFollowsItsNode) {
  particles.advance_to(scene, ticks_from_seconds(0.5));
  const Aabb before = particles.systems()[0].system.world_bounds();
  scene.nodes[1].translation = {-3, 0, 0};
  scene.world_transforms_dirty = true;
  update_world_transforms(scene);
  particles.advance_to(scene, ticks_from_seconds(1.0));
  const Aabb after = particles.systems()[0].system.world_bounds();
  EXPECT_LT(after.min.x, before.min.x - 1.0f);  // new particles are born at x = -3
}

// Posing before each step: an emitter on a moving node gives the same state
// whether the caller advances in 1/60 s or 1/25 s frames.
void slide(Scene& scene, Ticks t, void*) {
  scene.nodes[1].translation = {1.0f + 2.0f * static_cast<float>(seconds_from_ticks(t)), 0, 0};
  scene.world_transforms_dirty = true;
  update_world_transforms(scene);
}

TEST_F(FrontEndParticles, PosedStepsIgnoreTheFrameRate) {
  SceneParticles other = *SceneParticles::create(scene, 0);
  for (int f = 1; f <= 60; ++f) particles.advance_to(scene, f * (ticks_per_second / 60), slide);
  for (int f = 1; f <= 25; ++f) other.advance_to(scene, f * (ticks_per_second / 25), slide);
  const ParticlePool& a = particles.systems()[0].system.pool();
  const ParticlePool& b = other.systems()[0].system.pool();
  ASSERT_EQ(a.count, b.count);
  ASSERT_GT(a.count, 0u);
  for (std::uint32_t i = 0; i < a.count; ++i) EXPECT_EQ(to_float(a.position[i]), to_float(b.position[i]));
}

TEST_F(FrontEndParticles, ReleaseDestroysTheParticleResources) {
  const std::uint32_t meshes = backend.live_meshes();
  const std::uint32_t materials = backend.live_materials();
  EXPECT_EQ(meshes, 3u);                   // the cube and two particle meshes
  EXPECT_EQ(materials, 3u);                // the default material and two particle materials
  EXPECT_EQ(backend.live_textures(), 1u);  // the soft dot sprite, shared
  front.release();
  EXPECT_EQ(backend.live_meshes(), 0u);
  EXPECT_EQ(backend.live_materials(), 0u);
  EXPECT_EQ(backend.live_textures(), 0u);
}

TEST_F(FrontEndParticles, TextureIndexOutOfRangeIsAnError) {
  scene.particle_emitters[0].render.texture = 3;
  SceneParticles bad = *SceneParticles::create(scene, 0);
  const Status s = front.upload_particles(bad);
  EXPECT_EQ(s.code(), ErrorCode::invalid_argument);
  EXPECT_NE(s.message().find("render.texture 3"), std::string::npos);
}

}  // namespace
}  // namespace facet
