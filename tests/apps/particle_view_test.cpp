// The tools' particles (apps/common/gltf_view.h, frame_sequence.h): a view
// makes and uploads the chosen scene's systems, or refuses bad ones with
// nothing left uploaded; advance_particles steps on frame after frame as one
// advance from 0 would, replays for an earlier frame, and poses the scene
// before each step so that an emitter on an animated node follows it; the
// framing bounds hold the particles of every frame.
#include <gtest/gtest.h>

#include <vector>

#include "apps/common/frame_sequence.h"
#include "apps/common/gltf_view.h"
#include "backends/null/null_backend.h"
#include "runtime/animation/clip_builder.h"
#include "runtime/scene/hierarchy.h"
#include "runtime/scene/scene_query.h"
#include "tests/scene/scene_builders.h"

namespace facet::apps {
namespace {

using test::add_mesh;
using test::add_node;

// Born at 50 a second, straight up at 1 m/s, living 5 s.
ParticleSystemDesc rising() {
  ParticleSystemDesc d;
  d.capacity = 512;
  d.emitter.rate = 50.0f;
  d.emitter.speed = {1.0f, 1.0f};
  d.emitter.life = {5.0f, 5.0f};
  d.emitter.size = {0.05f, 0.05f};
  return d;
}

// Node 0 a box at the origin; node 1 an emitter at (2, 0, 0), moved by
// animation 0 along +x at 1 m/s from there when `animated`. Scene 0 holds
// both, scene 1 only the box.
Scene emitter_scene(bool animated) {
  Scene scene;
  add_node(scene, {0, 0, 0}, add_mesh(scene, {scene_no_index}));
  const std::uint32_t emitter = add_node(scene, {2, 0, 0});
  scene.nodes[emitter].name = "riser";
  scene.nodes[emitter].particle_emitter = 0;
  scene.particle_emitters.push_back(rising());
  if (animated) {
    const Vec3Key keys[] = {{0.0, {2, 0, 0}}, {10.0, {12, 0, 0}}};
    scene.animations.push_back(*ClipBuilder("slide").translation(emitter, keys).build());
  }
  scene.scenes = {{"", {0, emitter}}, {"", {0}}};
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  return scene;
}

std::vector<glm::vec3> positions(const SceneParticles& particles) {
  std::vector<glm::vec3> out;
  for (const SceneParticles::Entry& e : particles.systems())
    for (std::uint32_t i = 0; i < e.system.pool().count; ++i) out.push_back(to_float(e.system.pool().position[i]));
  return out;
}

TEST(ParticleView, PrepareMakesAndUploadsTheChosenScenesSystems) {
  Scene scene = emitter_scene(false);
  null::NullBackend backend;
  GltfView view(backend);
  ASSERT_TRUE(view.prepare(scene, {}, 1.5f).ok());
  ASSERT_EQ(view.particles().systems().size(), 1u);
  EXPECT_EQ(view.particles().systems()[0].node, 1u);
  EXPECT_STREQ(view.particles().systems()[0].system.desc().label, "riser");  // the node's name
  EXPECT_EQ(backend.live_meshes(), 2u);                                      // the box and the particles' dynamic mesh
  EXPECT_GT(view.front_end().particle_bytes(), 0u);
  EXPECT_EQ(view.particle_bytes(), view.particles().bytes() + view.front_end().particle_bytes());

  GltfView other(backend);
  GltfViewOptions box_only;
  box_only.scene = 1u;
  ASSERT_TRUE(other.prepare(scene, box_only, 1.5f).ok());
  EXPECT_TRUE(other.particles().systems().empty());
  EXPECT_EQ(other.particle_bytes(), 0u);
}

TEST(ParticleView, BadParticleDataIsRefusedWithNothingUploaded) {
  Scene scene = emitter_scene(false);
  scene.particle_emitters[0].capacity = 0;
  null::NullBackend backend;
  GltfView view(backend);
  const Status status = view.prepare(scene, {}, 1.5f);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.code(), ErrorCode::bad_format) << status.message();
  EXPECT_NE(status.message().find("particle emitter 0"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("capacity"), std::string::npos) << status.message();
  EXPECT_EQ(backend.live_meshes(), 0u);
  EXPECT_EQ(backend.live_materials(), 0u);
}

TEST(ParticleView, FramesInOrderStepOnAsOneAdvanceWould) {
  Scene scene = emitter_scene(true);
  SceneParticles stepped = *SceneParticles::create(scene, 0);
  for (std::uint32_t i = 0; i < 10; ++i) advance_particles(scene, stepped, frame_time(0.5, 12.0, i));
  const Ticks last = frame_time(0.5, 12.0, 9);
  EXPECT_EQ(stepped.time(), last);
  Scene fresh_scene = emitter_scene(true);
  SceneParticles once = *SceneParticles::create(fresh_scene, 0);
  advance_particles(fresh_scene, once, last);
  ASSERT_GT(positions(once).size(), 20u);
  EXPECT_EQ(positions(stepped), positions(once));
}

TEST(ParticleView, AnEarlierFrameReplaysFromZero) {
  Scene scene = emitter_scene(true);
  SceneParticles particles = *SceneParticles::create(scene, 0);
  advance_particles(scene, particles, ticks_from_seconds(3.0));
  const std::size_t at3 = positions(particles).size();
  advance_particles(scene, particles, ticks_from_seconds(1.0));
  EXPECT_EQ(particles.time(), ticks_from_seconds(1.0));
  EXPECT_LT(positions(particles).size(), at3);
  Scene fresh_scene = emitter_scene(true);
  SceneParticles fresh = *SceneParticles::create(fresh_scene, 0);
  advance_particles(fresh_scene, fresh, ticks_from_seconds(1.0));
  EXPECT_EQ(positions(particles), positions(fresh));
  EXPECT_EQ(scene.nodes[1].translation, fresh_scene.nodes[1].translation);  // posed at 1 s
  EXPECT_FLOAT_EQ(scene.nodes[1].translation.x, 3.0f);
}

// The clip moves the emitter at 1 m/s: each particle is born where the node is
// at its step, so the newest is near the node's place at the frame and the
// oldest near where it was 2 s before; unposed, all are born at x = 2.
TEST(ParticleView, EmittersOnAnimatedNodesFollowThemStepByStep) {
  Scene scene = emitter_scene(true);
  SceneParticles particles = *SceneParticles::create(scene, 0);
  advance_particles(scene, particles, ticks_from_seconds(2.0));
  const Aabb box = particles.systems()[0].system.world_bounds();
  EXPECT_NEAR(box.min.x, 2.0f - 0.05f, 0.03f);
  EXPECT_NEAR(box.max.x, 4.0f + 0.05f, 0.03f);
  EXPECT_FLOAT_EQ(scene.nodes[1].translation.x, 4.0f);

  Scene still = emitter_scene(true);
  SceneParticles unposed = *SceneParticles::create(still, 0);
  advance_particles(still, unposed, ticks_from_seconds(2.0), /*pose=*/false);
  const Aabb still_box = unposed.systems()[0].system.world_bounds();
  EXPECT_NEAR(still_box.max.x - still_box.min.x, 0.1f, 1e-3f);
  EXPECT_FLOAT_EQ(still.nodes[1].translation.x, 2.0f);  // left as it was
}

TEST(ParticleView, FramingBoundsHoldTheParticlesOfEveryFrame) {
  Scene scene = emitter_scene(true);
  scene.nodes[0].mesh = scene_no_index;  // emitter only: nothing else drawn
  SceneParticles particles = *SceneParticles::create(scene, 0);
  EXPECT_FALSE(bounds_over_frames(scene, 0, 0.0, 2.0, 4).has_value());
  const std::optional<Aabb> bounds = bounds_over_frames(scene, 0, 0.0, 2.0, 4, std::nullopt, &particles);
  ASSERT_TRUE(bounds.has_value());
  EXPECT_EQ(particles.time(), 0);  // left reset
  EXPECT_TRUE(positions(particles).empty());
  EXPECT_FLOAT_EQ(scene.nodes[1].translation.x, 2.0f);  // posed at the first frame
  // Frame 3 is 1.5 s in: particles up to 1.5 m above the emitter's path from
  // x = 2 to 3.5.
  EXPECT_NEAR(bounds->min.x, 2.0f - 0.05f, 0.03f);
  EXPECT_NEAR(bounds->max.x, 3.5f + 0.05f, 0.03f);
  EXPECT_NEAR(bounds->max.y, 1.5f + 0.05f, 0.03f);
  // The framing camera takes them: the view looks at their centre.
  GltfViewOptions options;
  options.framed_bounds = bounds;
  null::NullBackend backend;
  GltfView view(backend);
  ASSERT_TRUE(view.prepare(scene, options, 1.0f).ok());
  const glm::vec3 centre = bounds->center();
  const glm::vec4 in_view = view.frame().camera.view * glm::vec4(centre, 1.0f);
  EXPECT_NEAR(in_view.x, 0.0f, 1e-4f);
  EXPECT_NEAR(in_view.y, 0.0f, 1e-4f);
  EXPECT_LT(in_view.z, 0.0f);
}

}  // namespace
}  // namespace facet::apps
