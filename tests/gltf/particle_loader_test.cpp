// The glTF loader's FACET_particle_emitter (docs/PARTICLES.md) on the committed
// samples (apps/samples/particles, scripts/make-particle-samples.py) and on files
// the tests write themselves (gltf_builder.h): each sample gives its preset's
// desc (sparks with its overrides) on the emitter's node; each field is read as
// the file gives it, over a preset or the defaults; each malformed extension is
// refused with the file, the JSON pointer of the value at fault and why; no
// value in any field crashes the load or lets a desc through that the runtime
// would refuse. Last, validate_scene's particle checks on scenes built by hand.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/assets/validate_scene.h"
#include "runtime/particles/particle_system.h"
#include "runtime/particles/presets.h"
#include "runtime/scene/hierarchy.h"
#include "tests/gltf/gltf_builder.h"
#include "tests/gltf/scene_checks.h"
#include "tests/support/test_paths.h"

namespace facet {
namespace {

using nlohmann::json;
using test::GltfBuilder;
using test::Validity;

using test::contains;
using test::joined;
using test::load_text;

const std::string ext_at = "/nodes/0/extensions/FACET_particle_emitter";
const char* const white_png =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAAEElEQVR4AQEFAPr/AP////"
    "8J+wP9o9FJCgAAAABJRU5ErkJggg==";

// ---- a desc as text: every field, floats to 9 digits (exact for a float) ----------

std::string f(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", double(v));
  return text;
}
std::string v3(const glm::vec3& v) { return "(" + f(v.x) + " " + f(v.y) + " " + f(v.z) + ")"; }
std::string v4(const glm::vec4& v) { return "(" + f(v.x) + " " + f(v.y) + " " + f(v.z) + " " + f(v.w) + ")"; }
std::string r(const FloatRange& x) { return "[" + f(x.min) + " " + f(x.max) + "]"; }

struct ShapeText {
  std::string operator()(const PointShape&) const { return "point"; }
  std::string operator()(const BoxShape& s) const { return "box " + v3(s.half_extents); }
  std::string operator()(const SphereShape& s) const {
    return "sphere " + f(s.radius) + (s.surface_only ? " surface" : " volume");
  }
  std::string operator()(const ConeShape& s) const { return "cone " + f(s.angle) + " " + f(s.radius); }
  std::string operator()(const RingShape& s) const { return "ring " + f(s.radius) + " " + f(s.thickness); }
  std::string operator()(const MeshSurfaceShape& s) const {
    std::string out = "mesh";
    for (const glm::vec3& p : s.positions) out += " " + v3(p);
    out += " indices";
    for (std::uint32_t i : s.indices) out += " " + std::to_string(i);
    return out;
  }
};

struct AffectorText {
  std::string operator()(const GravityAffector& a) const { return "gravity " + v3(a.acceleration); }
  std::string operator()(const DragAffector& a) const { return "drag " + f(a.coefficient); }
  std::string operator()(const WindAffector& a) const { return "wind " + v3(a.velocity) + " " + f(a.coefficient); }
  std::string operator()(const TurbulenceAffector& a) const {
    return "turbulence " + f(a.strength) + " " + f(a.frequency) + " " + f(a.scroll) + " " + std::to_string(a.octaves);
  }
  std::string operator()(const AttractorAffector& a) const {
    return "attractor " + v3(a.position) + " " + f(a.strength) + " " + f(a.radius) + " " + f(a.min_distance) + " " +
           f(a.kill_distance);
  }
  std::string operator()(const ColorOverLifeAffector& a) const {
    std::string out = "color_over_life";
    for (const ColorStop& s : a.stops) out += " " + f(s.at) + ":" + v4(s.color);
    return out;
  }
  std::string operator()(const SizeOverLifeAffector& a) const {
    std::string out = "size_over_life";
    for (const SizeStop& s : a.stops) out += " " + f(s.at) + ":" + f(s.scale);
    return out;
  }
  std::string operator()(const RotationAffector& a) const { return "rotation " + f(a.damping); }
  std::string operator()(const FlipbookAffector& a) const {
    return "flipbook " + std::to_string(a.columns) + "x" + std::to_string(a.rows) + " " + std::to_string(a.frames) +
           " " + f(a.cycles) + " " + f(a.fps);
  }
  std::string operator()(const PlaneCollisionAffector& a) const {
    return "plane " + v3(a.normal) + " " + f(a.offset) + (a.kill ? " kill " : " bounce ") + f(a.restitution) + " " +
           f(a.friction);
  }
};

// Every field but the label, one group a line.
std::string describe(const ParticleSystemDesc& d) {
  std::string out = "capacity " + std::to_string(d.capacity) + " seed " + std::to_string(d.seed) + " step " +
                    f(d.step) + " integrator " + std::to_string(int(d.integrator)) + " space " +
                    std::to_string(int(d.space)) + " overflow " + std::to_string(int(d.overflow)) + "\n";
  const EmitterDesc& e = d.emitter;
  out += "shape " + std::visit(ShapeText{}, e.shape) + "\n";
  out += "rate " + f(e.rate) + " start " + f(e.start) + " duration " + f(e.duration) + " spread " + f(e.spread) +
         " axis_blend " + f(e.axis_blend) + "\n";
  out += "speed " + r(e.speed) + " life " + r(e.life) + " size " + r(e.size) + " rotation " + r(e.rotation) + " spin " +
         r(e.spin) + " color " + v4(e.color.min) + "-" + v4(e.color.max) + " inherit " + f(e.inherit_velocity) + "\n";
  for (const Burst& b : e.bursts)
    out += "burst " + f(b.time) + " " + std::to_string(b.count) + " x" + std::to_string(b.cycles) + " every " +
           f(b.interval) + "\n";
  for (const AffectorDesc& a : d.affectors) out += std::visit(AffectorText{}, a) + "\n";
  const ParticleRenderDesc& rd = d.render;
  out += "render " + std::to_string(int(rd.mode)) + " " + std::to_string(int(rd.blend)) + " " +
         std::to_string(int(rd.sprite)) + " texture " + std::to_string(rd.texture) + " atlas " +
         std::to_string(rd.atlas_columns) + "x" + std::to_string(rd.atlas_rows) + " stretch " + f(rd.stretch) + "\n";
  return out;
}

ParticleSystemDesc preset(const char* name) {
  std::optional<ParticleSystemDesc> p = particle_preset(name);
  EXPECT_TRUE(p.has_value()) << name;
  return p ? *p : ParticleSystemDesc{};
}

// ---- files -------------------------------------------------------------------------

std::string sample_path(std::string_view name) {
  return facet::test::source_dir() + "/apps/samples/particles/" + std::string(name) + ".gltf";
}

// Node 0 carries `emitter` as its FACET_particle_emitter (listed in extensionsUsed).
GltfBuilder emitter_file(const json& emitter) {
  GltfBuilder b;
  b.use_extension("FACET_particle_emitter", false);
  b.add_node({{"name", "emitter"}, {"extensions", {{"FACET_particle_emitter", emitter}}}});
  return b;
}

Result<LoadedScene> load(const GltfBuilder& b, Validity validity, const char* name = "particles.gltf") {
  const std::string text = b.text();
  b.dump(name, text, validity);
  return load_text(text);
}

// The desc node 0's emitter loads as (a failed test where the file does not load).
ParticleSystemDesc loaded_desc(const GltfBuilder& b) {
  Result<LoadedScene> loaded = load(b, Validity::valid);
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  if (!loaded.ok()) return {};
  test::expect_scene_invariants(*loaded);
  EXPECT_TRUE(loaded->warnings.empty()) << joined(loaded->warnings);
  EXPECT_EQ(loaded->scene.particle_emitters.size(), 1u);
  EXPECT_EQ(loaded->scene.nodes[0].particle_emitter, 0u);
  if (loaded->scene.particle_emitters.empty()) return {};
  return loaded->scene.particle_emitters[0];
}

// The refusal's whole message: "test.gltf: <pointer>: <why>".
void expect_refused(const GltfBuilder& b, const std::string& pointer, const std::string& why) {
  Result<LoadedScene> loaded = load(b, Validity::invalid);
  ASSERT_FALSE(loaded.ok()) << "loaded, expected a refusal at " << pointer;
  EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << loaded.error().message;
  EXPECT_EQ(loaded.error().message, "test.gltf: " + pointer + ": " + why);
}
void expect_refused(const json& emitter, const std::string& pointer, const std::string& why) {
  expect_refused(emitter_file(emitter), pointer, why);
}

// Mesh `add` primitives into b (each a primitive's attributes, mode and indices).
int add_triangle_mesh(GltfBuilder& b, const std::vector<float>& xyz, const std::vector<std::uint32_t>& indices) {
  const std::vector<float> normals = [&] {
    std::vector<float> n;
    for (std::size_t i = 0; i < xyz.size() / 3; ++i) n.insert(n.end(), {0, 0, 1});
    return n;
  }();
  json primitive = {{"attributes",
                     {{"POSITION", b.add_positions(xyz)},
                      {"NORMAL", b.add_values(normals, test::gl_float, "VEC3", false, test::gl_array_buffer)}}}};
  if (!indices.empty()) primitive["indices"] = b.add_indices(indices, test::gl_unsigned_short);
  return b.add_mesh(primitive);
}

// ---- the samples -------------------------------------------------------------------

// Node 2 of each sample is the emitter, named after its preset; nodes 0, 1 and 3
// are the ground, the camera and the light.
TEST(GltfParticleSamples, EachSampleIsItsPresetOnNode2) {
  ASSERT_EQ(particle_preset_names().size(), 6u);
  for (std::string_view name : particle_preset_names()) {
    SCOPED_TRACE(std::string(name));
    Result<LoadedScene> loaded = load_gltf(sample_path(name));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    test::expect_scene_invariants(*loaded);
    EXPECT_TRUE(loaded->warnings.empty()) << joined(loaded->warnings);
    const Scene& scene = loaded->scene;
    ASSERT_EQ(scene.nodes.size(), 4u);
    ASSERT_EQ(scene.particle_emitters.size(), 1u);
    EXPECT_EQ(scene.nodes[2].name, name);
    EXPECT_EQ(scene.nodes[2].particle_emitter, 0u);
    for (std::size_t n : {0u, 1u, 3u}) EXPECT_EQ(scene.nodes[n].particle_emitter, scene_no_index) << "node " << n;
    EXPECT_EQ(scene.nodes[0].mesh, 0u);
    EXPECT_EQ(scene.nodes[1].camera, 0u);
    EXPECT_EQ(scene.nodes[3].light, 0u);
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].type, PunctualLightType::directional);
    const ParticleSystemDesc& desc = scene.particle_emitters[0];
    EXPECT_EQ(desc.label, nullptr);
    if (name != "sparks") {
      EXPECT_EQ(describe(desc), describe(*particle_preset(name)));
    }
    EXPECT_TRUE(ParticleSystem::create(desc).ok());
  }
}

TEST(GltfParticleSamples, TheFlameNodeIsAnimated) {
  Result<LoadedScene> loaded = load_gltf(sample_path("flame"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->scene.animations.size(), 1u);
  const AnimationClip& clip = loaded->scene.animations[0];
  ASSERT_EQ(clip.channels.size(), 1u);
  EXPECT_EQ(clip.channels[0].node, 2u);
  EXPECT_EQ(clip.channels[0].path, AnimationPath::translation);
  EXPECT_EQ(clip.duration, 4 * ticks_per_second);
  // A loop: it ends where it starts.
  const std::vector<float>& values = clip.samplers[0].values;
  ASSERT_EQ(values.size(), 9u);
  EXPECT_EQ(std::vector<float>(values.begin(), values.begin() + 3), std::vector<float>(values.end() - 3, values.end()));
}

TEST(GltfParticleSamples, SparksOverridesItsPreset) {
  Result<LoadedScene> loaded = load_gltf(sample_path("sparks"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->scene.particle_emitters.size(), 1u);
  ParticleSystemDesc want = preset("sparks");
  want.capacity = 512;
  want.emitter.rate = 60.0f;
  want.emitter.speed = {4.0f, 9.0f};
  want.emitter.bursts = {Burst{0.0f, 80, 0, 2.0f}};
  PlaneCollisionAffector ground;
  ground.restitution = 0.35f;
  ground.friction = 0.5f;
  want.affectors = {GravityAffector{}, ground, DragAffector{0.2f},
                    ColorOverLifeAffector{{{0.0f, {1, 1, 1, 1}}, {1.0f, {0.9f, 0.2f, 0.05f, 0.0f}}}}};
  want.render.stretch = 0.06f;
  EXPECT_EQ(describe(loaded->scene.particle_emitters[0]), describe(want));
}

// ---- fields --------------------------------------------------------------------------

TEST(GltfParticleEmitter, AnEmptyObjectGivesTheDefaults) {
  EXPECT_EQ(describe(loaded_desc(emitter_file(json::object()))), describe(ParticleSystemDesc{}));
}

TEST(GltfParticleEmitter, EveryFieldIsRead) {
  const json emitter = {
      {"capacity", 100},
      {"seed", 18446744073709551615ull},
      {"step", 0.0125},
      {"integrator", "verlet"},
      {"space", "local"},
      {"overflow", "cap"},
      {"emitter",
       {{"shape", {{"type", "ring"}, {"radius", 2}, {"thickness", 0.25}}},
        {"rate", 12.5},
        {"bursts", {{{"time", 1}, {"count", 3}, {"cycles", 2}, {"interval", 0.5}}, {{"count", 7}}}},
        {"start", 0.5},
        {"duration", 3},
        {"spread", 0.75},
        {"axis_blend", 0.25},
        {"speed", {2, 3}},
        {"life", 1.5},
        {"size", {0.5, 1}},
        {"rotation", {-1, 1}},
        {"spin", 2},
        {"color", {{"min", {0.5, 0.25, 0, 1}}, {"max", {2, 1, 1, 0.5}}}},
        {"inherit_velocity", 0.75}}},
      {"affectors",
       {{{"type", "gravity"}, {"acceleration", {0, -2, 0.5}}},
        {{"type", "drag"}, {"coefficient", 0.25}},
        {{"type", "wind"}, {"velocity", {1, 2, 3}}, {"coefficient", 4}},
        {{"type", "turbulence"}, {"strength", 2}, {"frequency", 3}, {"scroll", -1}, {"octaves", 4}},
        {{"type", "attractor"},
         {"position", {1, 0, -1}},
         {"strength", -3},
         {"radius", 5},
         {"min_distance", 0.5},
         {"kill_distance", 0.25}},
        {{"type", "color_over_life"},
         {"stops",
          {{{"at", 0}, {"color", {1, 1, 1, 1}}},
           {{"at", 0.5}, {"color", {1, 0, 0, 1}}},
           {{"at", 0.5}, {"color", {0, 0, 1, 0.5}}}}}},
        {{"type", "size_over_life"}, {"stops", {{{"at", 0.25}, {"scale", 2}}}}},
        {{"type", "rotation"}, {"damping", 0.5}},
        {{"type", "flipbook"}, {"columns", 4}, {"rows", 2}, {"frames", 6}, {"cycles", 2}, {"fps", 12}},
        {{"type", "plane_collision"},
         {"normal", {0, 0, -1}},
         {"offset", 2},
         {"kill", true},
         {"restitution", 0},
         {"friction", 1}}}},
      {"render", {{"mode", "points"}, {"blend", "additive"}, {"sprite", "solid"}, {"atlas", {4, 2}}, {"stretch", 0.5}}},
      {"extras", {{"anything", {1, "two"}}}},
      {"extensions", json::object()}};
  ParticleSystemDesc want;
  want.capacity = 100;
  want.seed = 18446744073709551615ull;
  want.step = 0.0125f;
  want.integrator = Integrator::verlet;
  want.space = ParticleSpace::local;
  want.overflow = PoolOverflow::cap;
  EmitterDesc& e = want.emitter;
  e.shape = RingShape{2.0f, 0.25f};
  e.rate = 12.5f;
  e.bursts = {Burst{1.0f, 3, 2, 0.5f}, Burst{0.0f, 7, 1, 1.0f}};
  e.start = 0.5f;
  e.duration = 3.0f;
  e.spread = 0.75f;
  e.axis_blend = 0.25f;
  e.speed = {2.0f, 3.0f};
  e.life = {1.5f, 1.5f};
  e.size = {0.5f, 1.0f};
  e.rotation = {-1.0f, 1.0f};
  e.spin = {2.0f, 2.0f};
  e.color = {{0.5f, 0.25f, 0.0f, 1.0f}, {2.0f, 1.0f, 1.0f, 0.5f}};
  e.inherit_velocity = 0.75f;
  want.affectors = {
      GravityAffector{{0.0f, -2.0f, 0.5f}},
      DragAffector{0.25f},
      WindAffector{{1.0f, 2.0f, 3.0f}, 4.0f},
      TurbulenceAffector{2.0f, 3.0f, -1.0f, 4},
      AttractorAffector{{1.0f, 0.0f, -1.0f}, -3.0f, 5.0f, 0.5f, 0.25f},
      ColorOverLifeAffector{{{0.0f, {1, 1, 1, 1}}, {0.5f, {1, 0, 0, 1}}, {0.5f, {0, 0, 1, 0.5f}}}},
      SizeOverLifeAffector{{{0.25f, 2.0f}}},
      RotationAffector{0.5f},
      FlipbookAffector{4, 2, 6, 2.0f, 12.0f},
      PlaneCollisionAffector{{0.0f, 0.0f, -1.0f}, 2.0f, true, 0.0f, 1.0f},
  };
  want.render.mode = ParticleRenderMode::points;
  want.render.blend = ParticleBlend::additive;
  want.render.sprite = ParticleSprite::solid;
  want.render.atlas_columns = 4;
  want.render.atlas_rows = 2;
  want.render.stretch = 0.5f;
  const ParticleSystemDesc got = loaded_desc(emitter_file(emitter));
  EXPECT_EQ(describe(got), describe(want));
  EXPECT_EQ(got.label, nullptr);
}

TEST(GltfParticleEmitter, FieldsOverrideThePresetOneByOne) {
  ParticleSystemDesc want = preset("fountain");
  want.emitter.rate = 10.0f;
  want.emitter.color = {{0, 1, 0, 1}, {0, 1, 0, 1}};
  want.render.blend = ParticleBlend::additive;
  want.seed = 99;
  const json emitter = {{"preset", "fountain"},
                        {"seed", 99},
                        {"emitter", {{"rate", 10}, {"color", {0, 1, 0, 1}}}},
                        {"render", {{"blend", "additive"}}}};
  EXPECT_EQ(describe(loaded_desc(emitter_file(emitter))), describe(want));
}

// tinygltf drops empty arrays from an extension's Value; the loader reads the
// JSON itself, so [] clears a preset's list.
TEST(GltfParticleEmitter, EmptyListsReplaceThePresets) {
  ParticleSystemDesc want = preset("sparks");
  want.affectors.clear();
  want.emitter.bursts.clear();
  const json emitter = {{"preset", "sparks"}, {"affectors", json::array()}, {"emitter", {{"bursts", json::array()}}}};
  EXPECT_EQ(describe(loaded_desc(emitter_file(emitter))), describe(want));
}

TEST(GltfParticleEmitter, AShapeIsReplacedWhole) {
  ParticleSystemDesc want = preset("flame");  // a cone of angle 0.2, radius 0.12
  want.emitter.shape = ConeShape{ConeShape{}.angle, 0.5f};
  const json emitter = {{"preset", "flame"}, {"emitter", {{"shape", {{"type", "cone"}, {"radius", 0.5}}}}}};
  EXPECT_EQ(describe(loaded_desc(emitter_file(emitter))), describe(want));
}

// A float's bounds are floats: pi written in full rounds up, to float pi.
TEST(GltfParticleEmitter, PiIsWithinZeroToPi) {
  const ParticleSystemDesc got = loaded_desc(emitter_file(
      {{"emitter", {{"spread", 3.141592653589793}, {"shape", {{"type", "cone"}, {"angle", 3.141592653589793}}}}}}));
  EXPECT_EQ(got.emitter.spread, float(3.141592653589793));
  EXPECT_EQ(std::visit(ShapeText{}, got.emitter.shape), ShapeText{}(ConeShape{float(3.141592653589793), 0.0f}));
}

TEST(GltfParticleEmitter, AFloatTooSmallForAFloatIsNotAboveZero) {
  expect_refused({{"affectors", {{{"type", "attractor"}, {"min_distance", 1e-50}}}}},
                 ext_at + "/affectors/0/min_distance", "is 1e-50; it must be > 0");
}

TEST(GltfParticleEmitter, WholeFloatsAreIntegers) {
  const ParticleSystemDesc got = loaded_desc(emitter_file({{"capacity", 64.0}, {"seed", 5.0}}));
  EXPECT_EQ(got.capacity, 64u);
  EXPECT_EQ(got.seed, 5u);
}

TEST(GltfParticleEmitter, EachNodeGetsItsOwnEmitterInNodeOrder) {
  GltfBuilder b;
  b.use_extension("FACET_particle_emitter", false);
  b.add_node({{"children", {1, 2}}});
  b.add_node({{"extensions", {{"FACET_particle_emitter", {{"preset", "snow"}}}}}});
  b.add_node({{"extensions", {{"FACET_particle_emitter", {{"preset", "smoke"}}}}}});
  Result<LoadedScene> loaded = load(b, Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  ASSERT_EQ(scene.particle_emitters.size(), 2u);
  EXPECT_EQ(scene.nodes[0].particle_emitter, scene_no_index);
  EXPECT_EQ(scene.nodes[1].particle_emitter, 0u);
  EXPECT_EQ(scene.nodes[2].particle_emitter, 1u);
  EXPECT_EQ(describe(scene.particle_emitters[0]), describe(preset("snow")));
  EXPECT_EQ(describe(scene.particle_emitters[1]), describe(preset("smoke")));
}

// glTF texture i is scene texture i.
TEST(GltfParticleEmitter, TheTextureIsTheScenesTexture) {
  GltfBuilder b = emitter_file({{"render", {{"texture", 1}, {"atlas", {2, 2}}}}});
  b.doc()["images"] = {{{"uri", white_png}}};
  b.doc()["textures"] = {{{"source", 0}}, {{"source", 0}}};
  const ParticleSystemDesc got = loaded_desc(b);
  EXPECT_EQ(got.render.texture, 1u);
  EXPECT_EQ(got.render.atlas_columns, 2u);
}

// An emitter's texture is sampled, so its image is decoded; an image only a
// texture no one uses names is not.
TEST(GltfParticleEmitter, TheTexturesImageIsDecodedAndAnUnusedOneIsNot) {
  GltfBuilder b = emitter_file({{"render", {{"texture", 1}}}});
  b.doc()["images"] = {{{"uri", white_png}}, {{"uri", white_png}}};
  b.doc()["textures"] = {{{"source", 0}}, {{"source", 1}}};
  Result<LoadedScene> loaded = load(b, Validity::valid, "particle_texture.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  test::expect_scene_invariants(*loaded);
  const std::vector<SceneImage>& images = loaded->scene.images;
  ASSERT_EQ(images.size(), 2u);
  EXPECT_TRUE(images[0].unsampled);
  EXPECT_TRUE(images[0].pixels.empty());
  EXPECT_FALSE(images[1].unsampled);
  EXPECT_EQ(images[1].pixels.size(), 4u);
  EXPECT_EQ(loaded->memory.texture_bytes, 4u);
}

// The triangle primitives of the mesh, in order, one index list; the lines
// primitive is left out.
TEST(GltfParticleEmitter, AMeshShapeTakesTheMeshsTriangles) {
  GltfBuilder b = emitter_file({{"emitter", {{"shape", {{"type", "mesh"}, {"mesh", 0}}}}}});
  const std::vector<float> triangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<float> quad = {0, 0, 1, 2, 0, 1, 2, 2, 1, 0, 2, 1};
  const std::vector<float> line = {5, 5, 5, 6, 6, 6};
  const std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  auto attributes = [&](const std::vector<float>& xyz) {
    const std::vector<float> n(normals.begin(), normals.begin() + std::ptrdiff_t(xyz.size()));
    return json{{"POSITION", b.add_positions(xyz)},
                {"NORMAL", b.add_values(n, test::gl_float, "VEC3", false, test::gl_array_buffer)}};
  };
  json mesh = {
      {"primitives",
       {{{"attributes", attributes(triangle)}},
        {{"attributes", {{"POSITION", b.add_positions(line)}}}, {"mode", 1}},
        {{"attributes", attributes(quad)}, {"indices", b.add_indices({0, 1, 2, 0, 2, 3}, test::gl_unsigned_short)}}}}};
  b.doc()["meshes"].push_back(mesh);
  const ParticleSystemDesc got = loaded_desc(b);
  MeshSurfaceShape want;
  want.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}};
  want.indices = {0, 1, 2, 3, 4, 5, 3, 5, 6};
  EXPECT_EQ(std::visit(ShapeText{}, got.emitter.shape), ShapeText{}(want));
}

TEST(GltfParticleEmitter, AGlbLoadsItToo) {
  std::string text = emitter_file({{"preset", "fireworks"}}).text();
  while (text.size() % 4) text += ' ';
  std::vector<std::uint8_t> glb;
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) glb.push_back(std::uint8_t(v >> (8 * i)));
  };
  u32(0x46546C67), u32(2), u32(std::uint32_t(20 + text.size()));  // "glTF", version 2, length
  u32(std::uint32_t(text.size())), u32(0x4E4F534A);               // the JSON chunk
  glb.insert(glb.end(), text.begin(), text.end());
  Result<LoadedScene> loaded = load_gltf_from_memory(glb.data(), glb.size(), "test.glb", "");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->scene.particle_emitters.size(), 1u);
  EXPECT_EQ(describe(loaded->scene.particle_emitters[0]), describe(preset("fireworks")));
}

TEST(GltfParticleEmitter, ItMayBeRequired) {
  GltfBuilder b = emitter_file({{"preset", "smoke"}});
  b.doc()["extensionsRequired"] = {"FACET_particle_emitter"};
  EXPECT_EQ(describe(loaded_desc(b)), describe(preset("smoke")));
}

TEST(GltfParticleEmitter, NotListedInExtensionsUsedIsAWarning) {
  GltfBuilder b = emitter_file({{"preset", "smoke"}});
  b.doc().erase("extensionsUsed");
  Result<LoadedScene> loaded = load(b, Validity::invalid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->warnings.size(), 1u) << joined(loaded->warnings);
  EXPECT_EQ(loaded->warnings[0], "test.gltf: " + ext_at + ": FACET_particle_emitter is not listed in extensionsUsed");
  EXPECT_EQ(loaded->scene.particle_emitters.size(), 1u);
}

// ---- refusals --------------------------------------------------------------------------

const std::string top_keys =
    "FACET_particle_emitter takes preset, capacity, seed, step, integrator, space, overflow, emitter, affectors, "
    "render, extensions, extras";
const std::string emitter_keys =
    "emitter takes shape, rate, bursts, start, duration, spread, axis_blend, speed, life, size, rotation, spin, "
    "color, inherit_velocity";

TEST(GltfParticleErrors, UnknownKeys) {
  expect_refused({{"capacty", 5}}, ext_at + "/capacty", "unknown key; " + top_keys);
  expect_refused({{"emitter", {{"sped", 1}}}}, ext_at + "/emitter/sped", "unknown key; " + emitter_keys);
  expect_refused({{"emitter", {{"shape", {{"type", "box"}, {"radius", 1}}}}}}, ext_at + "/emitter/shape/radius",
                 "unknown key; a box shape takes type, half_extents");
  expect_refused({{"affectors", {{{"type", "drag"}, {"k", 1}}}}}, ext_at + "/affectors/0/k",
                 "unknown key; a drag affector takes type, coefficient");
  expect_refused({{"render", {{"colour", 1}}}}, ext_at + "/render/colour",
                 "unknown key; render takes mode, blend, sprite, texture, atlas, stretch");
  expect_refused({{"emitter", {{"bursts", {{{"count", 1}, {"every", 2}}}}}}}, ext_at + "/emitter/bursts/0/every",
                 "unknown key; a burst takes time, count, cycles, interval");
  // RFC 6901: "~" and "/" escaped in the pointer.
  expect_refused({{"emitter", {{"a/b~c", 1}}}}, ext_at + "/emitter/a~1b~0c", "unknown key; " + emitter_keys);
}

TEST(GltfParticleErrors, WrongTypes) {
  expect_refused(json(5), ext_at, "is a number; it must be an object");
  expect_refused({{"capacity", "many"}}, ext_at + "/capacity", "is a string; it must be an integer");
  expect_refused({{"capacity", nullptr}}, ext_at + "/capacity", "is null; it must be an integer");
  expect_refused({{"capacity", 2.5}}, ext_at + "/capacity", "is 2.5; it must be an integer");
  expect_refused({{"preset", 3}}, ext_at + "/preset", "is a number; it must be a string");
  expect_refused({{"emitter", json::array()}}, ext_at + "/emitter", "is an array; it must be an object");
  expect_refused({{"emitter", {{"rate", {1}}}}}, ext_at + "/emitter/rate", "is an array; it must be a number");
  expect_refused({{"emitter", {{"speed", "fast"}}}}, ext_at + "/emitter/speed",
                 "is a string; it must be a number or an array [min, max]");
  expect_refused({{"emitter", {{"speed", {1, 2, 3}}}}}, ext_at + "/emitter/speed",
                 "has 3 elements; it must be a number or an array [min, max]");
  expect_refused({{"emitter", {{"color", {1, 1, 1}}}}}, ext_at + "/emitter/color",
                 "has 3 elements; it must be an array of 4 numbers (linear r, g, b, a)");
  expect_refused({{"emitter", {{"color", {{"min", {1, 1, 1, 1}}}}}}}, ext_at + "/emitter/color",
                 "a colour range needs both min and max");
  expect_refused({{"emitter", {{"shape", {{"type", "sphere"}, {"surface_only", 1}}}}}},
                 ext_at + "/emitter/shape/surface_only", "is a number; it must be true or false");
  expect_refused({{"emitter", {{"bursts", json::array({json::array({"count", 1})})}}}}, ext_at + "/emitter/bursts/0",
                 "is an array; it must be an object");
  expect_refused({{"emitter", {{"bursts", json::object()}}}}, ext_at + "/emitter/bursts",
                 "is an object; it must be an array of bursts");
  expect_refused({{"affectors", json::object()}}, ext_at + "/affectors",
                 "is an object; it must be an array of affectors");
  expect_refused({{"affectors", {{{"type", "gravity"}, {"acceleration", {0, "down", 0}}}}}},
                 ext_at + "/affectors/0/acceleration/1", "is a string; it must be a number");
  expect_refused({{"render", {{"atlas", 4}}}}, ext_at + "/render/atlas",
                 "is a number; it must be an array [columns, rows]");
  expect_refused({{"extensions", {1}}}, ext_at + "/extensions", "is an array; it must be an object");
}

TEST(GltfParticleErrors, BadEnumStrings) {
  expect_refused({{"render", {{"blend", "addative"}}}}, ext_at + "/render/blend",
                 "'addative' is not one of alpha, additive");
  expect_refused({{"render", {{"mode", "quad"}}}}, ext_at + "/render/mode",
                 "'quad' is not one of billboard, stretched, points");
  expect_refused({{"render", {{"sprite", "star"}}}}, ext_at + "/render/sprite", "'star' is not one of soft_dot, solid");
  expect_refused({{"preset", "embers"}}, ext_at + "/preset",
                 "'embers' is not one of fireworks, flame, fountain, smoke, snow, sparks");
  expect_refused({{"integrator", "rk4"}}, ext_at + "/integrator", "'rk4' is not one of euler, verlet");
  expect_refused({{"space", "screen"}}, ext_at + "/space", "'screen' is not one of world, local");
  expect_refused({{"overflow", "grow"}}, ext_at + "/overflow", "'grow' is not one of replace_oldest, cap");
  expect_refused({{"affectors", {{{"type", "magnet"}}}}}, ext_at + "/affectors/0/type",
                 "'magnet' is not one of gravity, drag, wind, turbulence, attractor, color_over_life, size_over_life, "
                 "rotation, flipbook, plane_collision");
  expect_refused({{"emitter", {{"shape", {{"type", "torus"}}}}}}, ext_at + "/emitter/shape/type",
                 "'torus' is not one of point, box, sphere, cone, ring, mesh");
  expect_refused({{"emitter", {{"shape", json::object()}}}}, ext_at + "/emitter/shape",
                 "needs a type (point, box, sphere, cone, ring or mesh)");
  expect_refused({{"affectors", {json::object()}}}, ext_at + "/affectors/0",
                 "needs a type (gravity, drag, wind, turbulence, attractor, color_over_life, size_over_life, rotation, "
                 "flipbook or plane_collision)");
}

TEST(GltfParticleErrors, OutOfRange) {
  expect_refused({{"affectors", {{{"type", "gravity"}}, {{"type", "plane_collision"}, {"restitution", 1.5}}}}},
                 ext_at + "/affectors/1/restitution", "is 1.5; it must be within [0, 1]");
  expect_refused({{"capacity", 0}}, ext_at + "/capacity", "is 0; it must be within [1, 65536]");
  expect_refused({{"capacity", 65537}}, ext_at + "/capacity", "is 65537; it must be within [1, 65536]");
  // tinygltf would have cast this to int: 1.
  expect_refused({{"capacity", 4294967297ull}}, ext_at + "/capacity", "is 4294967297; it must be within [1, 65536]");
  expect_refused({{"seed", -1}}, ext_at + "/seed", "is -1; it must be within [0, 18446744073709551615]");
  expect_refused({{"step", 0}}, ext_at + "/step", "is 0; it must be within [1/48000 s, 1 s]");
  expect_refused({{"step", 2}}, ext_at + "/step", "is 2; it must be within [1/48000 s, 1 s]");
  expect_refused({{"step", 0.01001}}, ext_at + "/step",
                 "is 0.01001; it must be a whole number of ticks of 1/48000 s (1/120 s is 400)");
  expect_refused({{"emitter", {{"rate", -1}}}}, ext_at + "/emitter/rate", "is -1; it must be within [0, 1000000]");
  expect_refused({{"emitter", {{"spread", 4}}}}, ext_at + "/emitter/spread", "is 4; it must be within [0, 3.14159265]");
  expect_refused({{"emitter", {{"life", 0}}}}, ext_at + "/emitter/life", "is 0; a particle must live > 0 s");
  expect_refused({{"emitter", {{"life", {-1, 2}}}}}, ext_at + "/emitter/life/0", "is -1; it must be >= 0");
  expect_refused({{"emitter", {{"speed", {5, 3}}}}}, ext_at + "/emitter/speed", "is [5, 3]; min must not be above max");
  expect_refused({{"emitter", {{"size", -0.1}}}}, ext_at + "/emitter/size", "is -0.1; it must be >= 0");
  expect_refused({{"emitter", {{"rotation", 1e39}}}}, ext_at + "/emitter/rotation",
                 "is 1e+39; it must be a finite number within a 32-bit float's range");
  expect_refused({{"emitter", {{"color", {{"min", {1, 1, 1, 1}}, {"max", {1, 1, 1, 2}}}}}}},
                 ext_at + "/emitter/color/max/3", "is 2; it must be within [0, 1]");
  expect_refused({{"emitter", {{"color", {-1, 1, 1, 1}}}}}, ext_at + "/emitter/color/0", "is -1; it must be >= 0");
  expect_refused({{"emitter", {{"shape", {{"type", "cone"}, {"angle", 3.5}}}}}}, ext_at + "/emitter/shape/angle",
                 "is 3.5; it must be within [0, 3.14159265]");
  expect_refused({{"emitter", {{"shape", {{"type", "box"}, {"half_extents", {1, -1, 1}}}}}}},
                 ext_at + "/emitter/shape/half_extents/1", "is -1; it must be >= 0");
  expect_refused({{"emitter", {{"bursts", {{{"count", 5}, {"cycles", 0}, {"interval", 0}}}}}}},
                 ext_at + "/emitter/bursts/0/interval",
                 "is 0; it must be > 0 when the burst repeats (cycles 0 or above 1)");
  expect_refused({{"emitter", {{"bursts", {{{"count", -5}}}}}}}, ext_at + "/emitter/bursts/0/count",
                 "is -5; it must be within [0, 4294967295]");
  expect_refused({{"affectors", {{{"type", "turbulence"}, {"octaves", 5}}}}}, ext_at + "/affectors/0/octaves",
                 "is 5; it must be within [1, 4]");
  expect_refused({{"affectors", {{{"type", "attractor"}, {"min_distance", 0}}}}}, ext_at + "/affectors/0/min_distance",
                 "is 0; it must be > 0");
  expect_refused({{"affectors", {{{"type", "plane_collision"}, {"normal", {0, 2, 0}}}}}},
                 ext_at + "/affectors/0/normal", "has length 2; it must be a unit vector (within 0.001)");
  expect_refused({{"affectors", {{{"type", "flipbook"}, {"columns", 2}, {"rows", 2}, {"frames", 5}}}}},
                 ext_at + "/affectors/0/frames", "is 5; it must be within [0, 4]");
  expect_refused({{"render", {{"atlas", {300, 300}}}}}, ext_at + "/render/atlas",
                 "has 300 x 300 frames; columns x rows must be at most 65536");
  expect_refused({{"render", {{"atlas", {0, 1}}}}}, ext_at + "/render/atlas/0", "is 0; it must be within [1, 65536]");
}

TEST(GltfParticleErrors, GradientStops) {
  auto colour = [](const json& stops) {
    return json{{"affectors", {{{"type", "color_over_life"}, {"stops", stops}}}}};
  };
  const json white = {1, 1, 1, 1};
  expect_refused(colour({{{"at", 0.5}, {"color", white}}, {{"at", 0.2}, {"color", white}}}),
                 ext_at + "/affectors/0/stops/1/at", "is 0.2; it must not be below the stop before it (0.5)");
  expect_refused(colour(json::array()), ext_at + "/affectors/0/stops", "has 0 stops; it must have 1 to 8");
  json nine = json::array();
  for (int i = 0; i < 9; ++i) nine.push_back({{"at", i / 8.0}, {"color", white}});
  expect_refused(colour(nine), ext_at + "/affectors/0/stops", "has 9 stops; it must have 1 to 8");
  expect_refused(colour({{{"at", 0}}}), ext_at + "/affectors/0/stops/0", "a stop needs at and color");
  expect_refused(colour({{{"at", 1.5}, {"color", white}}}), ext_at + "/affectors/0/stops/0/at",
                 "is 1.5; it must be within [0, 1]");
  expect_refused({{"affectors", {{{"type", "color_over_life"}}}}}, ext_at + "/affectors/0",
                 "a color_over_life affector needs stops");
  expect_refused({{"affectors", {{{"type", "size_over_life"}, {"stops", {{{"at", 0}, {"scale", -1}}}}}}}},
                 ext_at + "/affectors/0/stops/0/scale", "is -1; it must be >= 0");
}

TEST(GltfParticleErrors, TextureIndexOutOfRange) {
  expect_refused({{"render", {{"texture", 0}}}}, ext_at + "/render/texture",
                 "texture 0 does not exist (the file has 0)");
  GltfBuilder b = emitter_file({{"render", {{"texture", 1}}}});
  b.doc()["images"] = {{{"uri", white_png}}};
  b.doc()["textures"] = {{{"source", 0}}};
  expect_refused(b, ext_at + "/render/texture", "texture 1 does not exist (the file has 1)");
  expect_refused({{"render", {{"texture", -1}}}}, ext_at + "/render/texture",
                 "is -1; it must be within [0, 4294967294]");
}

TEST(GltfParticleErrors, MeshShapes) {
  const json shape_mesh = {{"emitter", {{"shape", {{"type", "mesh"}, {"mesh", 5}}}}}};
  GltfBuilder missing = emitter_file(shape_mesh);
  add_triangle_mesh(missing, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
  expect_refused(missing, ext_at + "/emitter/shape/mesh", "mesh 5 does not exist (the file has 1)");

  GltfBuilder points = emitter_file({{"emitter", {{"shape", {{"type", "mesh"}, {"mesh", 0}}}}}});
  points.add_mesh({{"attributes", {{"POSITION", points.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0})}}}, {"mode", 0}});
  expect_refused(points, ext_at + "/emitter/shape/mesh",
                 "mesh 0 has no triangles (an emitter's mesh shape needs a triangle primitive)");

  GltfBuilder flat = emitter_file({{"emitter", {{"shape", {{"type", "mesh"}, {"mesh", 0}}}}}});
  add_triangle_mesh(flat, {1, 1, 1, 1, 1, 1, 1, 1, 1}, {});
  expect_refused(flat, ext_at + "/emitter/shape/mesh", "mesh 0's triangles have no area (every one is degenerate)");

  expect_refused({{"emitter", {{"shape", {{"type", "mesh"}}}}}}, ext_at + "/emitter/shape",
                 "a mesh shape needs a mesh (a glTF mesh index)");
  expect_refused({{"emitter", {{"shape", {{"type", "mesh"}, {"mesh", "ground"}}}}}}, ext_at + "/emitter/shape/mesh",
                 "is a string; it must be an integer");
}

TEST(GltfParticleErrors, ThePointerNamesTheNode) {
  GltfBuilder b;
  b.use_extension("FACET_particle_emitter", false);
  b.add_node({{"children", {1, 2}}});
  b.add_node({{"extensions", {{"FACET_particle_emitter", {{"preset", "snow"}}}}}});
  b.add_node({{"extensions", {{"FACET_particle_emitter", {{"capacity", 0}}}}}});
  expect_refused(b, "/nodes/2/extensions/FACET_particle_emitter/capacity", "is 0; it must be within [1, 65536]");
}

// ---- nothing crashes ---------------------------------------------------------------------

// Every value of every emitter in the fuzz seed (tests/fuzz/corpus/gltf, which
// names every shape, affector and render field) replaced by each of a set of
// wrong or odd values, and each member removed: each file loads or is refused
// with a message naming the file, and what loads passes validate_scene and
// makes its systems.
TEST(GltfParticleRobustness, NoValueInAnyFieldCrashesTheLoad) {
  const std::vector<std::uint8_t> bytes =
      test::read_file(facet::test::source_dir() + "/tests/fuzz/corpus/gltf/particle_emitters.gltf");
  const json seed = json::parse(bytes.begin(), bytes.end());
  ASSERT_TRUE(load_text(seed.dump()).ok());
  // Pointers to every value inside the extension objects.
  std::vector<json::json_pointer> pointers;
  const std::function<void(const json&, const json::json_pointer&)> walk = [&](const json& v,
                                                                               const json::json_pointer& at) {
    pointers.push_back(at);
    if (v.is_object())
      for (const auto& [key, value] : v.items()) walk(value, at / key);
    if (v.is_array())
      for (std::size_t i = 0; i < v.size(); ++i) walk(v[i], at / i);
  };
  for (std::size_t n = 0; n < seed["nodes"].size(); ++n)
    if (seed["nodes"][n].contains("extensions"))
      walk(seed["nodes"][n]["extensions"]["FACET_particle_emitter"],
           json::json_pointer("/nodes/" + std::to_string(n) + "/extensions/FACET_particle_emitter"));
  ASSERT_GT(pointers.size(), 150u);
  const json odd[] = {nullptr, true, "x", -1, 0, 0.5, 1e39, 4294967297ull, json::array(), json::object(), {1, 2, 3}};
  int loads = 0, loaded_ok = 0;
  auto check = [&](const json& doc) {
    ++loads;
    Result<LoadedScene> loaded = load_text(doc.dump());
    if (!loaded.ok()) {
      EXPECT_TRUE(contains(loaded.error().message, "test.gltf: ")) << loaded.error().message;
      return;
    }
    ++loaded_ok;
    EXPECT_TRUE(validate_scene(loaded->scene).ok()) << validate_scene(loaded->scene).message();
    for (const ParticleSystemDesc& desc : loaded->scene.particle_emitters)
      EXPECT_TRUE(ParticleSystem::create(desc).ok()) << describe(desc);
  };
  for (const json::json_pointer& at : pointers) {
    for (const json& value : odd) {
      json doc = seed;
      doc[at] = value;
      check(doc);
    }
    if (!at.empty() && !at.parent_pointer().empty() && seed[at.parent_pointer()].is_object()) {
      json doc = seed;
      doc[at.parent_pointer()].erase(at.back());
      check(doc);
    }
  }
  // Some replacements are valid (a 0 where 0 is allowed): both outcomes happened.
  EXPECT_GT(loaded_ok, 0);
  EXPECT_LT(loaded_ok, loads);
}

// ---- validate_scene ------------------------------------------------------------------------

Scene scene_with(const ParticleSystemDesc& desc) {
  Scene scene;
  scene.nodes.resize(1);
  scene.nodes[0].particle_emitter = 0;
  scene.particle_emitters.push_back(desc);
  scene.scenes.push_back({"", {0}});
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  return scene;
}

TEST(SceneParticleValidation, APresetPasses) {
  for (std::string_view name : particle_preset_names()) {
    const Status s = validate_scene(scene_with(*particle_preset(name)));
    EXPECT_TRUE(s.ok()) << name << ": " << s.message();
  }
}

TEST(SceneParticleValidation, TheNodesEmitterMustExist) {
  Scene scene = scene_with(ParticleSystemDesc{});
  scene.particle_emitters.clear();
  const Status s = validate_scene(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "node 0: particle emitter 0 is not a particle emitter");
}

TEST(SceneParticleValidation, TheTextureMustExist) {
  ParticleSystemDesc desc;
  desc.render.texture = 2;
  const Status s = validate_scene(scene_with(desc));
  EXPECT_EQ(s.message(), "particle emitter 0: texture 2 is not a texture");
}

TEST(SceneParticleValidation, TheDescMustPassValidateParticleDesc) {
  ParticleSystemDesc desc;
  desc.capacity = 0;
  const Status s = validate_scene(scene_with(desc));
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "particle emitter 0: " + validate_particle_desc(desc).message());
}

TEST(SceneParticleValidation, TheShapeMustPassTheEmitter) {
  ParticleSystemDesc desc;
  desc.emitter.shape = MeshSurfaceShape{};  // no triangles: Emitter::create refuses it
  const Result<Emitter> emitter = Emitter::create(desc.emitter, nullptr);
  ASSERT_FALSE(emitter.ok());
  const Status own = validate_particle_desc(desc);
  const Status s = validate_scene(scene_with(desc));
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "particle emitter 0: " + (own.ok() ? emitter.error().message : own.message()));
}

}  // namespace
}  // namespace facet
