// The built-in demo scenes on the null backend, which records what it is given:
// the registry, resource ownership, what each scene draws, and the SPHERE10K
// scene's camera, light and animation against SOFT-PEERS.md §1.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "apps/common/demo_scene.h"
#include "backends/null/null_backend.h"
#include "backends/soft/soft_backend.h"
#include "runtime/backend/image.h"

namespace facet::apps {
namespace {

// A small target; the null backend reads nothing from its pixels.
class DemoScenesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Image> made = Image::create(800, 480, PixelFormat::xrgb8888);
    ASSERT_TRUE(made.ok());
    image_ = std::move(*made);
    target_.color = image_.surface();
  }

  std::unique_ptr<DemoInstance> load(const char* name) {
    const DemoScene* scene = find_demo_scene(name);
    EXPECT_NE(scene, nullptr) << name;
    if (!scene) return nullptr;
    Result<std::unique_ptr<DemoInstance>> instance = scene->load(backend_);
    EXPECT_TRUE(instance.ok()) << name << ": " << (instance.ok() ? "" : instance.error().message);
    return instance.ok() ? std::move(*instance) : nullptr;
  }

  Image image_;
  RenderTarget target_;
  null::NullBackend backend_;
};

TEST(DemoRegistry, ListsEveryScene) {
  const char* expected[] = {"cube",
                            "icosphere",
                            "triangles",
                            "sphere10k",
                            "fixture_f",
                            "procedural",
                            "overdraw",
                            "handheld",
                            "tentacle",
                            "particles",
                            "particles_fireworks",
                            "particles_flame",
                            "particles_fountain",
                            "particles_smoke",
                            "particles_snow",
                            "particles_sparks"};
  ASSERT_EQ(demo_scenes().size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    EXPECT_STREQ(demo_scenes()[i].name, expected[i]);
    EXPECT_EQ(find_demo_scene(expected[i]), &demo_scenes()[i]);
    EXPECT_NE(std::string(demo_scenes()[i].summary), "");
  }
  EXPECT_EQ(
      demo_scene_names(),
      "cube, icosphere, triangles, sphere10k, fixture_f, procedural, overdraw, handheld, tentacle, particles, "
      "particles_fireworks, particles_flame, particles_fountain, particles_smoke, particles_snow, particles_sparks");
  EXPECT_EQ(demo_scene_names("|"),
            "cube|icosphere|triangles|sphere10k|fixture_f|procedural|overdraw|handheld|tentacle|particles|"
            "particles_fireworks|particles_flame|particles_fountain|particles_smoke|particles_snow|particles_sparks");
}

TEST(DemoRegistry, UnknownNamesAreNotFound) {
  EXPECT_EQ(find_demo_scene(""), nullptr);
  EXPECT_EQ(find_demo_scene("Cube"), nullptr);
  EXPECT_EQ(find_demo_scene("cube "), nullptr);
}

TEST_F(DemoScenesTest, EverySceneRendersAndReleasesItsResources) {
  for (const DemoScene& scene : demo_scenes()) {
    {
      std::unique_ptr<DemoInstance> instance = load(scene.name);
      ASSERT_NE(instance, nullptr);
      EXPECT_GT(backend_.live_meshes(), 0u) << scene.name;
      EXPECT_GT(backend_.live_materials(), 0u) << scene.name;
      const std::uint32_t ended = backend_.frames_ended();
      for (std::uint32_t frame : {0u, 1u, 57u}) {
        ASSERT_TRUE(instance->render(target_, frame).ok()) << scene.name;
        EXPECT_GT(backend_.stats().draws, 0u) << scene.name;
      }
      EXPECT_EQ(backend_.frames_ended(), ended + 3) << scene.name;
    }
    EXPECT_EQ(backend_.live_meshes(), 0u) << scene.name;
    EXPECT_EQ(backend_.live_textures(), 0u) << scene.name;
    EXPECT_EQ(backend_.live_materials(), 0u) << scene.name;
  }
}

TEST_F(DemoScenesTest, ARefusedTargetIsReported) {
  std::unique_ptr<DemoInstance> instance = load("cube");
  ASSERT_NE(instance, nullptr);
  RenderTarget no_pixels = target_;
  no_pixels.color.pixels = nullptr;
  const Status status = instance->render(no_pixels, 0);
  EXPECT_EQ(status.code(), ErrorCode::invalid_argument);
  EXPECT_TRUE(instance->render(target_, 0).ok());  // nothing was left half begun
}

TEST_F(DemoScenesTest, TriangleCounts) {
  const std::pair<const char*, std::uint64_t> expected[] = {
      {"cube", 12},     {"icosphere", 960}, {"triangles", 200}, {"sphere10k", 10000},
      {"fixture_f", 8}, {"procedural", 12}, {"handheld", 532}};
  for (const auto& [name, triangles] : expected) {
    std::unique_ptr<DemoInstance> instance = load(name);
    ASSERT_NE(instance, nullptr);
    ASSERT_TRUE(instance->render(target_, 3).ok());
    EXPECT_EQ(backend_.stats().triangles_submitted, triangles) << name;
  }
}

TEST_F(DemoScenesTest, AnimationIsAFunctionOfTheFrameNumber) {
  const std::pair<const char*, std::uint32_t> turns[] = {{"cube", 120},      {"icosphere", 180},  {"triangles", 360},
                                                         {"sphere10k", 100}, {"procedural", 150}, {"handheld", 240}};
  for (const auto& [name, frames_per_turn] : turns) {
    std::unique_ptr<DemoInstance> instance = load(name);
    ASSERT_NE(instance, nullptr);
    ASSERT_TRUE(instance->render(target_, 5).ok());
    const glm::mat4 at5 = backend_.recorded_draws().at(0).model;
    ASSERT_TRUE(instance->render(target_, 6).ok());
    EXPECT_NE(backend_.recorded_draws().at(0).model, at5) << name << " does not move";
    ASSERT_TRUE(instance->render(target_, 5 + frames_per_turn).ok());
    EXPECT_EQ(backend_.recorded_draws().at(0).model, at5) << name << " after one turn";
  }
}

// One skinned, morphed draw: the identity as model, 12 joint matrices that
// sway frame to frame and repeat after the 4 s (120-frame) period, the breath's
// weight 1 at 1 s and 0 at 2 s.
TEST_F(DemoScenesTest, TentacleIsSkinnedMorphedAndLoops) {
  std::unique_ptr<DemoInstance> instance = load("tentacle");
  ASSERT_NE(instance, nullptr);
  ASSERT_TRUE(instance->render(target_, 30).ok());
  ASSERT_EQ(backend_.recorded_draws().size(), 1u);
  const DrawDesc at30 = backend_.recorded_draws()[0];
  EXPECT_EQ(at30.model, glm::mat4(1.0f));
  ASSERT_NE(at30.joint_matrices, nullptr);
  ASSERT_EQ(at30.morph_weight_count, 1u);
  EXPECT_FLOAT_EQ(at30.morph_weights[0], 1.0f);
  const glm::mat4 tip30 = at30.joint_matrices[11];
  ASSERT_TRUE(instance->render(target_, 60).ok());
  EXPECT_FLOAT_EQ(backend_.recorded_draws()[0].morph_weights[0], 0.0f);
  EXPECT_NE(backend_.recorded_draws()[0].joint_matrices[11], tip30);
  ASSERT_TRUE(instance->render(target_, 150).ok());
  EXPECT_EQ(backend_.recorded_draws()[0].joint_matrices[11], tip30);
}

// Cube 12 + orb 224 + floor 288 triangles, then the bar and its three icons (2
// each), blended over everything without depth; two lights and ambient; two
// RGB565 textures; the whole frame repeats after 240 frames.
TEST_F(DemoScenesTest, HandheldDrawsItsObjectsThenTheStatusBar) {
  std::unique_ptr<DemoInstance> instance = load("handheld");
  ASSERT_NE(instance, nullptr);
  EXPECT_EQ(backend_.live_textures(), 2u);
  ASSERT_TRUE(instance->render(target_, 17).ok());
  const std::vector<DrawDesc> at17 = backend_.recorded_draws();
  ASSERT_EQ(at17.size(), 7u);
  EXPECT_EQ(backend_.material_desc(at17[0].material)->shading, Shading::gouraud);
  EXPECT_TRUE(backend_.material_desc(at17[0].material)->base_color_texture);
  EXPECT_EQ(backend_.material_desc(at17[1].material)->shading, Shading::phong);
  EXPECT_EQ(backend_.material_desc(at17[2].material)->shading, Shading::flat);
  for (std::size_t i = 3; i < at17.size(); ++i) {
    const MaterialDesc& hud = *backend_.material_desc(at17[i].material);
    EXPECT_TRUE(hud.unlit) << i;
    EXPECT_EQ(hud.blend, BlendMode::alpha) << i;
    EXPECT_FALSE(hud.depth_test) << i;
  }
  const LightSet& lights = backend_.recorded_frame().lights;
  ASSERT_EQ(lights.count, 3u);
  EXPECT_EQ(lights.lights[0].type, LightType::directional);
  EXPECT_EQ(lights.lights[1].type, LightType::point);
  EXPECT_EQ(lights.lights[2].type, LightType::ambient);
  ASSERT_TRUE(instance->render(target_, 17 + 240).ok());
  for (std::size_t i = 0; i < at17.size(); ++i) EXPECT_EQ(backend_.recorded_draws()[i].model, at17[i].model) << i;
  ASSERT_TRUE(instance->render(target_, 18).ok());
  EXPECT_NE(backend_.recorded_draws()[1].model, at17[1].model) << "the orb does not move";
}

TEST_F(DemoScenesTest, FixtureFIsStillAndUsesIdentityCamera) {
  std::unique_ptr<DemoInstance> instance = load("fixture_f");
  ASSERT_NE(instance, nullptr);
  ASSERT_TRUE(instance->render(target_, 0).ok());
  EXPECT_EQ(backend_.recorded_frame().camera.view, glm::mat4(1.0f));
  EXPECT_EQ(backend_.recorded_frame().camera.projection, glm::mat4(1.0f));
  EXPECT_EQ(backend_.recorded_draws().at(0).model, glm::mat4(1.0f));
  EXPECT_EQ(backend_.recorded_frame().lights.count, 0u);
  ASSERT_TRUE(instance->render(target_, 99).ok());
  EXPECT_EQ(backend_.recorded_draws().at(0).model, glm::mat4(1.0f));
}

// SOFT-PEERS.md §1: glFrustum(-0.1, 0.1, -0.06, 0.06, 0.1, 10) at 800 x 480,
// clear RGB (32, 32, 48), I = 0.15 + 0.85 max(0, N.L), L = normalize(0.5, 0.7, 1).
TEST_F(DemoScenesTest, Sphere10kFrameMatchesTheBenchmark) {
  std::unique_ptr<DemoInstance> instance = load("sphere10k");
  ASSERT_NE(instance, nullptr);
  ASSERT_TRUE(instance->render(target_, 0).ok());
  const FrameDesc& frame = backend_.recorded_frame();
  EXPECT_EQ(frame.clear.color_value, (Rgba8{32, 32, 48, 0xFF}));
  EXPECT_TRUE(frame.clear.color);
  EXPECT_TRUE(frame.clear.depth);
  EXPECT_EQ(frame.camera.view, glm::mat4(1.0f));

  const glm::mat4& p = frame.camera.projection;
  EXPECT_FLOAT_EQ(p[0][0], 1.0f);          // 2n / (r - l) = 0.2 / 0.2
  EXPECT_FLOAT_EQ(p[1][1], 0.2f / 0.12f);  // 2n / (t - b)
  EXPECT_FLOAT_EQ(p[2][0], 0.0f);
  EXPECT_FLOAT_EQ(p[2][1], 0.0f);
  EXPECT_FLOAT_EQ(p[2][2], -10.1f / 9.9f);  // -(f + n) / (f - n)
  EXPECT_FLOAT_EQ(p[2][3], -1.0f);
  EXPECT_FLOAT_EQ(p[3][2], -2.0f / 9.9f);  // -2 f n / (f - n)
  EXPECT_FLOAT_EQ(p[3][3], 0.0f);

  ASSERT_EQ(frame.lights.count, 2u);
  const LightDesc& sun = frame.lights.lights[0];
  EXPECT_EQ(sun.type, LightType::directional);
  EXPECT_EQ(sun.color, glm::vec3(0.85f));
  const glm::vec3 towards_light = glm::normalize(glm::vec3(0.5f, 0.7f, 1.0f));
  for (int axis = 0; axis < 3; ++axis) EXPECT_FLOAT_EQ(sun.direction[axis], -towards_light[axis]);
  EXPECT_EQ(frame.lights.lights[1].type, LightType::ambient);
  EXPECT_EQ(frame.lights.lights[1].color, glm::vec3(0.15f));

  // M(0) = T(0, 0, -2.2); M(25) turns +X a quarter turn about +Y, onto -Z.
  glm::mat4 translate(1.0f);
  translate[3] = {0, 0, -2.2f, 1};
  EXPECT_EQ(backend_.recorded_draws().at(0).model, translate);
  ASSERT_TRUE(instance->render(target_, 25).ok());
  const glm::vec4 x = backend_.recorded_draws().at(0).model * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(x.x, 0.0f, 1e-6f);
  EXPECT_NEAR(x.y, 0.0f, 1e-6f);
  EXPECT_NEAR(x.z, -3.2f, 1e-6f);
}

TEST_F(DemoScenesTest, Sphere10kKeepsTheSphereRoundAtOtherAspects) {
  std::unique_ptr<DemoInstance> instance = load("sphere10k");
  ASSERT_NE(instance, nullptr);
  target_.viewport = {0, 0, 480, 480};
  ASSERT_TRUE(instance->render(target_, 0).ok());
  const glm::mat4& p = backend_.recorded_frame().camera.projection;
  EXPECT_FLOAT_EQ(p[0][0], p[1][1]);
}

// The particle scenes: the ground and pedestals first, then one draw per
// system with particles, unlit, blended, depth tested without depth writes;
// their memory reported.
TEST_F(DemoScenesTest, ParticleScenesDrawTheirSystemsAfterTheOpaqueDraws) {
  const std::pair<const char*, std::uint32_t> systems[] = {
      {"particles", 6},       {"particles_fireworks", 1}, {"particles_flame", 1}, {"particles_fountain", 1},
      {"particles_smoke", 1}, {"particles_snow", 1},      {"particles_sparks", 1}};
  for (const auto& [name, count] : systems) {
    std::unique_ptr<DemoInstance> instance = load(name);
    ASSERT_NE(instance, nullptr);
    EXPECT_GT(instance->particle_bytes(), 0u) << name;
    ASSERT_TRUE(instance->render(target_, 0).ok()) << name;
    const auto& draws = backend_.recorded_draws();
    ASSERT_GT(draws.size(), count) << name;
    for (std::size_t i = 0; i < draws.size(); ++i) {
      const MaterialDesc* m = backend_.material_desc(draws[i].material);
      ASSERT_NE(m, nullptr) << name;
      const bool particle = i + count >= draws.size();
      EXPECT_EQ(m->blend != BlendMode::opaque, particle) << name << " draw " << i;
      EXPECT_EQ(m->depth_write, !particle) << name << " draw " << i;
      EXPECT_TRUE(m->depth_test) << name << " draw " << i;
      if (particle) {
        EXPECT_GT(draws[i].index_count, 0u) << name << " draw " << i;
      }
    }
  }
  std::unique_ptr<DemoInstance> cube = load("cube");
  ASSERT_NE(cube, nullptr);
  EXPECT_EQ(cube->particle_bytes(), 0u);
}

// Frame f is the same picture reached from frame 0 on, directly, or back from
// a later frame (the particles replay), on the software backend; the next
// frame differs. The sparks' emitter moves, so each step's pose counts.
TEST(ParticleDemoScenes, AFrameIsTheSameWhateverFramesCameBefore) {
  Image image = *Image::create(64, 48, PixelFormat::xrgb8888);
  RenderTarget target;
  target.color = image.surface();
  for (const char* name : {"particles_sparks", "particles"}) {
    SCOPED_TRACE(name);
    soft::SoftBackend backend;
    auto render = [&](DemoInstance& scene, std::uint32_t frame) {
      EXPECT_TRUE(scene.render(target, frame).ok());
      return image.pixels;
    };
    std::unique_ptr<DemoInstance> direct = std::move(*find_demo_scene(name)->load(backend));
    const std::vector<std::uint8_t> at6 = render(*direct, 6);
    EXPECT_NE(render(*direct, 7), at6);
    std::unique_ptr<DemoInstance> in_order = std::move(*find_demo_scene(name)->load(backend));
    for (std::uint32_t f = 0; f < 6; ++f) render(*in_order, f);
    EXPECT_EQ(render(*in_order, 6), at6);
    std::unique_ptr<DemoInstance> back = std::move(*find_demo_scene(name)->load(backend));
    render(*back, 40);
    EXPECT_EQ(render(*back, 6), at6);
    EXPECT_EQ(render(*back, 6), at6);  // the same frame again: nothing stepped
  }
}

}  // namespace
}  // namespace facet::apps
