// The glTF loader's animation, skin and morph target import on files the tests
// write themselves (gltf_builder.h): each malformed file is refused with the
// file and the JSON pointer of the object at fault, each valid one loads with
// the file's values exactly (key times in ticks, normalized integers converted,
// joint sets merged, identity inverse bind matrices, default weights). Last,
// validate_scene's deformation checks on scenes built by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/assets/validate_scene.h"
#include "runtime/scene/hierarchy.h"
#include "tests/gltf/gltf_builder.h"
#include "tests/gltf/scene_checks.h"

namespace facet {
namespace {

using nlohmann::json;
using test::GltfBuilder;
using test::Validity;

using test::any_contains;
using test::contains;
using test::joined;
using test::load_text;

// Loads the builder's file (dumped for the validator as `validity`).
Result<LoadedScene> load(const GltfBuilder& b, Validity validity, const char* name = "animation.gltf") {
  const std::string text = b.text();
  b.dump(name, text, validity);
  return load_text(text);
}

// The refusal's message, which must start with the file and `pointer`.
void expect_refused(const GltfBuilder& b, const std::string& pointer, const std::string& why,
                    ErrorCode code = ErrorCode::bad_format) {
  Result<LoadedScene> loaded = load(b, Validity::invalid);
  ASSERT_FALSE(loaded.ok()) << "loaded, expected a refusal at " << pointer;
  EXPECT_EQ(loaded.code(), code) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "test.gltf: " + pointer + ": ")) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, why)) << loaded.error().message;
}

// A triangle with normals on node 0 ("mesh" 0); `extra` goes into its primitive.
GltfBuilder triangle(const json& extra = json::object()) {
  GltfBuilder b;
  json primitive = {{"attributes",
                     {{"POSITION", b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0})},
                      {"NORMAL", b.add_values(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, test::gl_float, "VEC3",
                                              false, test::gl_array_buffer)}}}};
  primitive.update(extra);
  b.add_node({{"mesh", b.add_mesh(primitive)}});
  return b;
}

struct SamplerSpec {
  std::vector<float> times;
  int output = -1;  // accessor
  std::string interpolation = "LINEAR";
};

// Animation 0 gets a sampler (its input from `times`); its index.
int add_sampler(GltfBuilder& b, const SamplerSpec& s) {
  json sampler = {{"input", b.add_values(s.times, test::gl_float, "SCALAR")}, {"output", s.output}};
  if (!s.interpolation.empty()) sampler["interpolation"] = s.interpolation;
  json& animation = b.doc()["animations"][0];
  animation["samplers"].push_back(sampler);
  if (!animation.contains("channels")) animation["channels"] = json::array();
  return int(animation["samplers"].size() - 1);
}

void add_channel(GltfBuilder& b, int sampler, const json& target) {
  b.doc()["animations"][0]["channels"].push_back({{"sampler", sampler}, {"target", target}});
}

// A triangle whose node 0 is translated by `values` (VEC3 floats) at `times`.
GltfBuilder translated(const std::vector<float>& times, const std::vector<float>& values,
                       const std::string& interpolation = "LINEAR") {
  GltfBuilder b = triangle();
  const int output = b.add_values(values, test::gl_float, "VEC3");
  add_channel(b, add_sampler(b, {times, output, interpolation}), {{"node", 0}, {"path", "translation"}});
  return b;
}

// ---- animations: refusals ---------------------------------------------------------

TEST(GltfAnimationErrors, DecreasingKeyTimesNameTheKey) {
  expect_refused(translated({0, 1, 0.5f}, std::vector<float>(9, 0)), "/animations/0/samplers/0/input",
                 "key times must increase (key 2 at 0.5 s follows 1 s)");
}

TEST(GltfAnimationErrors, EqualKeyTimesAreRefused) {
  expect_refused(translated({0, 1.5f, 1.5f}, std::vector<float>(9, 0)), "/animations/0/samplers/0/input",
                 "key times must increase (key 2 at 1.5 s follows 1.5 s)");
}

TEST(GltfAnimationErrors, KeyTimesOnTheSameTickAreRefused) {
  // 1 s and 1.000001 s are 0.048 ticks apart: one tick of 1/48000 s.
  expect_refused(translated({0, 1, 1.000001f}, std::vector<float>(9, 0)), "/animations/0/samplers/0/input",
                 "round to the same tick of 1/48000 s");
}

TEST(GltfAnimationErrors, ANegativeKeyTimeIsRefused) {
  expect_refused(translated({-0.5f, 1}, std::vector<float>(6, 0)), "/animations/0/samplers/0/input",
                 "key times must not be negative (key 0 at -0.5 s)");
}

TEST(GltfAnimationErrors, KeyTimesMustBeFloats) {
  GltfBuilder b = triangle();
  const int output = b.add_values(std::vector<float>(6, 0), test::gl_float, "VEC3");
  const int input = b.add_values(std::vector<std::uint8_t>{0, 1, 0, 0}, test::gl_unsigned_byte, "SCALAR");
  b.doc()["accessors"][input]["count"] = 2;
  b.doc()["animations"][0] = {{"samplers", {{{"input", input}, {"output", output}}}},
                              {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}};
  expect_refused(b, "/animations/0/samplers/0/input", "has a component type not allowed here");
}

TEST(GltfAnimationErrors, AnOutputOfTheWrongCountNamesWhatItNeeds) {
  expect_refused(translated({0, 1, 2}, std::vector<float>(6, 0)), "/animations/0/samplers/0/output",
                 "holds 6 numbers; 3 keys of translation need 9 (3 a key)");
}

TEST(GltfAnimationErrors, CubicSplineNeedsThreeValuesAKey) {
  expect_refused(translated({0, 1}, std::vector<float>(6, 0), "CUBICSPLINE"), "/animations/0/samplers/0/output",
                 "holds 6 numbers; 2 keys of CUBICSPLINE translation need 18 (9 a key)");
}

TEST(GltfAnimationErrors, AnUnknownInterpolationIsRefused) {
  expect_refused(translated({0, 1}, std::vector<float>(6, 0), "SMOOTH"), "/animations/0/samplers/0/interpolation",
                 "'SMOOTH' is not STEP, LINEAR or CUBICSPLINE");
}

TEST(GltfAnimationErrors, RotationsMustBeVec4) {
  GltfBuilder b = triangle();
  const int output = b.add_values(std::vector<float>(6, 0), test::gl_float, "VEC3");
  add_channel(b, add_sampler(b, {{0, 1}, output}), {{"node", 0}, {"path", "rotation"}});
  expect_refused(b, "/animations/0/samplers/0/output", "is not VEC4");
}

TEST(GltfAnimationErrors, IntegerRotationsMustBeNormalized) {
  GltfBuilder b = triangle();
  const int output = b.add_values(std::vector<std::int16_t>{0, 0, 0, 1, 0, 0, 0, 1}, test::gl_short, "VEC4");
  add_channel(b, add_sampler(b, {{0, 1}, output}), {{"node", 0}, {"path", "rotation"}});
  expect_refused(b, "/animations/0/samplers/0/output", "integer rotation values must be normalized");
}

TEST(GltfAnimationErrors, TranslationsMustBeFloats) {
  GltfBuilder b = triangle();
  const int output = b.add_values(std::vector<std::int16_t>{0, 0, 0, 0, 0, 0, 1, 1}, test::gl_short, "VEC3", true);
  b.doc()["accessors"][output]["count"] = 2;
  add_channel(b, add_sampler(b, {{0, 1}, output}), {{"node", 0}, {"path", "translation"}});
  expect_refused(b, "/animations/0/samplers/0/output", "has a component type not allowed here");
}

TEST(GltfAnimationErrors, WeightsOfANodeWithoutMorphTargetsAreRefused) {
  GltfBuilder b = triangle();
  const int output = b.add_values(std::vector<float>{0, 1}, test::gl_float, "SCALAR");
  add_channel(b, add_sampler(b, {{0, 1}, output}), {{"node", 0}, {"path", "weights"}});
  expect_refused(b, "/animations/0/channels/0/target/node", "node 0 has no mesh with morph targets");
}

TEST(GltfAnimationErrors, ANodeWithAMatrixCannotBeAnimated) {
  GltfBuilder b = translated({0, 1}, std::vector<float>(6, 0));
  b.doc()["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  expect_refused(b, "/animations/0/channels/0/target/node", "node 0 has a matrix");
}

TEST(GltfAnimationErrors, AMissingTargetNodeIsNamed) {
  GltfBuilder b = translated({0, 1}, std::vector<float>(6, 0));
  b.doc()["animations"][0]["channels"][0]["target"]["node"] = 5;
  expect_refused(b, "/animations/0/channels/0/target/node", "node 5 does not exist");
}

TEST(GltfAnimationErrors, AChannelWithoutASamplerIsNamed) {
  GltfBuilder b = translated({0, 1}, std::vector<float>(6, 0));
  b.doc()["animations"][0]["channels"][0].erase("sampler");
  expect_refused(b, "/animations/0/channels/0/sampler", "missing (required)");
}

// tinygltf drops a channel without a target node; the pointer of every later
// channel still names the file's.
TEST(GltfAnimationErrors, ChannelPointersSurviveASkippedChannel) {
  GltfBuilder b = translated({0, 1}, std::vector<float>(6, 0));
  json& channels = b.doc()["animations"][0]["channels"];
  channels.insert(channels.begin(), json{{"sampler", 0}, {"target", {{"path", "pointer"}}}});
  channels[1]["sampler"] = 7;
  expect_refused(b, "/animations/0/channels/1/sampler", "sampler 7 does not exist");
}

TEST(GltfAnimationErrors, ASamplerSharedByChannelsOfDifferentSizesIsRefused) {
  GltfBuilder b = translated({0, 1}, std::vector<float>(6, 0));
  add_channel(b, 0, {{"node", 0}, {"path", "rotation"}});
  expect_refused(b, "/animations/0/channels/1/sampler", "needs 3 values a key, this one 4");
}

// ---- animations: what loads ---------------------------------------------------------

TEST(GltfAnimations, KeyTimesBecomeTicksAndValuesStayAsGiven) {
  GltfBuilder b = translated({0.25f, 0.5f, 1.25f}, {1, 2, 3, 4, 5, 6, 7, 8, 9}, "STEP");
  b.doc()["animations"][0]["name"] = "slide";
  Result<LoadedScene> loaded = load(b, Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->scene.animations.size(), 1u);
  const AnimationClip& clip = loaded->scene.animations[0];
  EXPECT_EQ(clip.name, "slide");
  EXPECT_EQ(clip.start, 12000);
  EXPECT_EQ(clip.duration, 60000);
  ASSERT_EQ(clip.samplers.size(), 1u);
  const AnimationSampler& s = clip.samplers[0];
  EXPECT_EQ(s.times, (std::vector<Ticks>{12000, 24000, 60000}));
  EXPECT_EQ(s.values, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(s.components, 3u);
  EXPECT_EQ(s.interpolation, Interpolation::step);
  ASSERT_EQ(clip.channels.size(), 1u);
  EXPECT_EQ(clip.channels[0].node, 0u);
  EXPECT_EQ(clip.channels[0].path, AnimationPath::translation);
  EXPECT_EQ(clip.channels[0].sampler, 0u);
  EXPECT_TRUE(loaded->warnings.empty()) << joined(loaded->warnings);
  test::expect_scene_invariants(*loaded);
}

TEST(GltfAnimations, InterpolationDefaultsToLinear) {
  Result<LoadedScene> loaded = load(translated({0, 1}, std::vector<float>(6, 0), ""), Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->scene.animations[0].samplers[0].interpolation, Interpolation::linear);
}

TEST(GltfAnimations, NormalizedShortRotationsConvertAndStayUnnormalized) {
  GltfBuilder b = triangle();
  const int output =
      b.add_values(std::vector<std::int16_t>{0, 0, 0, 32767, 16384, 0, 0, -32768}, test::gl_short, "VEC4", true);
  add_channel(b, add_sampler(b, {{0, 1}, output}), {{"node", 0}, {"path", "rotation"}});
  Result<LoadedScene> loaded = load(b, Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const AnimationSampler& s = loaded->scene.animations[0].samplers[0];
  EXPECT_EQ(s.components, 4u);
  EXPECT_EQ(s.values, (std::vector<float>{0, 0, 0, 1, float(16384 / 32767.0), 0, 0, -1}));
}

TEST(GltfAnimations, ChannelsFacetDoesNotPlayAreSkippedWithAWarning) {
  GltfBuilder b = translated({0, 1}, std::vector<float>(6, 0));
  json& channels = b.doc()["animations"][0]["channels"];
  channels.insert(channels.begin(), json{{"sampler", 0}, {"target", {{"path", "pointer"}}}});
  channels.push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "pointer"}}}});
  Result<LoadedScene> loaded = load(b, Validity::invalid);  // "pointer" needs KHR_animation_pointer
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->scene.animations[0].channels.size(), 1u);
  EXPECT_EQ(loaded->scene.animations[0].channels[0].path, AnimationPath::translation);
  EXPECT_TRUE(any_contains(loaded->warnings, "test.gltf: /animations/0/channels/0/target: no node"))
      << joined(loaded->warnings);
  EXPECT_TRUE(any_contains(loaded->warnings, "test.gltf: /animations/0/channels/2/target/path: 'pointer'"))
      << joined(loaded->warnings);
}

TEST(GltfAnimations, ADuplicateTargetIsWarnedOf) {
  GltfBuilder b = translated({0, 1}, std::vector<float>(6, 0));
  add_channel(b, 0, {{"node", 0}, {"path", "translation"}});
  Result<LoadedScene> loaded = load(b, Validity::invalid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->scene.animations[0].channels.size(), 2u);
  EXPECT_EQ(loaded->scene.animations[0].samplers.size(), 1u) << "one sampler, shared";
  EXPECT_TRUE(any_contains(loaded->warnings, "/animations/0/channels/1/target: node 0's translation"))
      << joined(loaded->warnings);
}

// Unused samplers do not reach the clip; the channels' indices follow.
TEST(GltfAnimations, UnusedSamplersAreLeftOut) {
  GltfBuilder b = triangle();
  add_sampler(b, {{0, 1}, b.add_values(std::vector<float>(6, 0), test::gl_float, "VEC3")});
  const int used = add_sampler(b, {{0, 2}, b.add_values(std::vector<float>{1, 1, 1, 2, 2, 2}, test::gl_float, "VEC3")});
  add_channel(b, used, {{"node", 0}, {"path", "scale"}});
  Result<LoadedScene> loaded = load(b, Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const AnimationClip& clip = loaded->scene.animations[0];
  ASSERT_EQ(clip.samplers.size(), 1u);
  EXPECT_EQ(clip.channels[0].sampler, 0u);
  EXPECT_EQ(clip.samplers[0].times.back(), 96000);
  EXPECT_EQ(clip.duration, 96000);
}

// ---- morph targets ----------------------------------------------------------------

// The triangle with `count` POSITION targets (target t moves every vertex by t+1 in z).
GltfBuilder morphed(std::size_t count) {
  GltfBuilder b;
  json targets = json::array();
  for (std::size_t t = 0; t < count; ++t) {
    const float z = float(t + 1);
    targets.push_back({{"POSITION", b.add_values(std::vector<float>{0, 0, z, 0, 0, z, 0, 0, z}, test::gl_float, "VEC3",
                                                 false, test::gl_array_buffer)}});
  }
  json primitive = {{"attributes",
                     {{"POSITION", b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0})},
                      {"NORMAL", b.add_values(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, test::gl_float, "VEC3",
                                              false, test::gl_array_buffer)}}},
                    {"targets", targets}};
  b.doc()["meshes"].push_back({{"name", "blob"}, {"primitives", {primitive}}});
  b.add_node({{"mesh", 0}});
  return b;
}

TEST(GltfMorphErrors, MoreThanEightTargetsAreUnsupported) {
  expect_refused(morphed(9), "/meshes/0/primitives/0/targets", "9 morph targets (mesh 'blob'); facet morphs at most 8",
                 ErrorCode::unsupported);
}

TEST(GltfMorphErrors, PrimitivesWithDifferentTargetCountsAreRefused) {
  GltfBuilder b = morphed(2);
  json second = b.doc()["meshes"][0]["primitives"][0];
  second["targets"].erase(1);
  b.doc()["meshes"][0]["primitives"].push_back(second);
  expect_refused(b, "/meshes/0/primitives/1/targets", "1 morph targets, primitive 0 has 2");
}

TEST(GltfMorphErrors, MeshWeightsMustMatchTheTargets) {
  GltfBuilder b = morphed(2);
  b.doc()["meshes"][0]["weights"] = {0.5, 0.25, 1};
  expect_refused(b, "/meshes/0/weights", "3 weights for 2 morph targets");
}

TEST(GltfMorphErrors, NodeWeightsMustMatchTheTargets) {
  GltfBuilder b = morphed(2);
  b.doc()["nodes"][0]["weights"] = {0.5};
  expect_refused(b, "/nodes/0/weights", "1 weights for the 2 morph targets of mesh 0");
}

TEST(GltfMorphErrors, WeightsChannelsNeedOneValueATarget) {
  GltfBuilder b = morphed(2);
  const int output = b.add_values(std::vector<float>{0, 1, 1}, test::gl_float, "SCALAR");
  add_channel(b, add_sampler(b, {{0, 1}, output}), {{"node", 0}, {"path", "weights"}});
  expect_refused(b, "/animations/0/samplers/0/output", "holds 3 numbers; 2 keys of weights need 4 (2 a key)");
}

TEST(GltfMorphTargets, TargetsAndWeightsLoadAsGiven) {
  GltfBuilder b = morphed(2);
  json& target1 = b.doc()["meshes"][0]["primitives"][0]["targets"][1];
  target1["NORMAL"] = b.add_values(std::vector<float>{0.5f, 0, 0, 0, 0.5f, 0, 0, 0, -0.5f}, test::gl_float, "VEC3",
                                   false, test::gl_array_buffer);
  target1["TANGENT"] = b.add_values(std::vector<float>(9, 0), test::gl_float, "VEC3", false, test::gl_array_buffer);
  b.doc()["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = b.add_values(
      std::vector<float>{1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, test::gl_float, "VEC4", false, test::gl_array_buffer);
  b.doc()["meshes"][0]["weights"] = {0.25, 0.5};
  b.add_node({{"mesh", 0}, {"weights", {1, 0}}});
  b.doc()["scenes"][0]["nodes"].push_back(1);
  // Weights animated as normalized unsigned bytes: 255 is 1.
  const int output = b.add_values(std::vector<std::uint8_t>{0, 255, 51, 0}, test::gl_unsigned_byte, "SCALAR", true);
  add_channel(b, add_sampler(b, {{0, 1}, output}), {{"node", 1}, {"path", "weights"}});
  Result<LoadedScene> loaded = load(b, Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  EXPECT_EQ(scene.meshes[0].weights, (std::vector<float>{0.25f, 0.5f}));
  EXPECT_EQ(scene.nodes[0].weights, (std::vector<float>{0.25f, 0.5f})) << "the mesh's defaults";
  EXPECT_EQ(scene.nodes[1].weights, (std::vector<float>{1, 0}));
  const MeshData& d = scene.meshes[0].primitives[0].data;
  ASSERT_EQ(d.morph_targets.size(), 2u);
  EXPECT_EQ(d.morph_targets[0].positions, (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}));
  EXPECT_TRUE(d.morph_targets[0].normals.empty());
  EXPECT_EQ(d.morph_targets[1].positions, (std::vector<float>{0, 0, 2, 0, 0, 2, 0, 0, 2}));
  EXPECT_EQ(d.morph_targets[1].normals, (std::vector<float>{0.5f, 0, 0, 0, 0.5f, 0, 0, 0, -0.5f}));
  EXPECT_EQ(scene.meshes[0].primitives[0].bounds.max.z, 0.0f) << "the base positions' bounds";
  const AnimationSampler& s = scene.animations[0].samplers[0];
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.values, (std::vector<float>{0, 1, 0.2f, 0}));
  EXPECT_TRUE(loaded->warnings.empty()) << joined(loaded->warnings);
  test::expect_scene_invariants(*loaded);
}

TEST(GltfMorphTargets, WeightsDefaultToZeros) {
  Result<LoadedScene> loaded = load(morphed(3), Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->scene.meshes[0].weights, (std::vector<float>{0, 0, 0}));
  EXPECT_EQ(loaded->scene.nodes[0].weights, (std::vector<float>{0, 0, 0}));
}

// ---- skins --------------------------------------------------------------------------

// A triangle skinned by `joints` (VEC4 of ushort) and `weights` (VEC4 of
// normalized ubyte) to skin 0 of `joint_count` joint nodes (nodes 1.., node 1
// their common root), without inverse bind matrices; the mesh node is 0.
GltfBuilder skinned(const std::vector<std::uint16_t>& joints, const std::vector<std::uint8_t>& weights,
                    std::size_t joint_count = 3) {
  GltfBuilder b = triangle();
  json& attributes = b.doc()["meshes"][0]["primitives"][0]["attributes"];
  attributes["JOINTS_0"] = b.add_attribute(joints, test::gl_unsigned_short, "VEC4");
  attributes["WEIGHTS_0"] = b.add_attribute(weights, test::gl_unsigned_byte, "VEC4", true);
  json skin = {{"joints", json::array()}};
  for (std::size_t j = 0; j < joint_count; ++j) {
    const int node = b.add_node({{"name", "joint " + std::to_string(j)}});
    skin["joints"].push_back(node);
    if (j == 0) b.doc()["scenes"][0]["nodes"].push_back(node);
    else b.doc()["nodes"][1]["children"].push_back(node);
  }
  b.doc()["skins"].push_back(skin);
  b.doc()["nodes"][0]["skin"] = 0;
  return b;
}

const std::vector<std::uint16_t> three_joints = {0, 1, 0, 0, 1, 2, 0, 0, 2, 0, 0, 0};
const std::vector<std::uint8_t> full_weights = {255, 0, 0, 0, 0, 255, 0, 0, 255, 0, 0, 0};

// Four float weights of 1e38 sum past a float's range: still normalized to a sum
// of 1 (a quarter each), not divided by infinity to all 0.
TEST(GltfSkins, WeightsWhoseSumOverflowsAFloatAreNormalized) {
  GltfBuilder b = skinned({0, 1, 2, 0, 0, 1, 2, 0, 0, 1, 2, 0}, full_weights);
  b.doc()["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] =
      b.add_attribute(std::vector<float>(12, 1e38f), test::gl_float, "VEC4");
  Result<LoadedScene> loaded = load(b, Validity::invalid, "huge_weights.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const std::vector<float>& w = loaded->scene.meshes[0].primitives[0].data.weights;
  ASSERT_EQ(w.size(), 12u);
  for (std::size_t v = 0; v < 3; ++v) {
    EXPECT_FLOAT_EQ(w[4 * v] + w[4 * v + 1] + w[4 * v + 2] + w[4 * v + 3], 1.0f) << "vertex " << v;
    EXPECT_GT(w[4 * v], 0.0f) << "vertex " << v;
  }
}

TEST(GltfSkinErrors, JointsOfFloatsAreRefused) {
  GltfBuilder b = skinned(three_joints, full_weights);
  b.doc()["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
      b.add_attribute(std::vector<float>{0, 1, 0, 0, 1, 2, 0, 0, 2, 0, 0, 0}, test::gl_float, "VEC4");
  expect_refused(b, "/meshes/0/primitives/0/attributes/JOINTS_0", "joints must be unsigned byte or unsigned short");
}

TEST(GltfSkinErrors, JointsWithoutWeightsAreRefused) {
  GltfBuilder b = skinned(three_joints, full_weights);
  b.doc()["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
  expect_refused(b, "/meshes/0/primitives/0/attributes/JOINTS_0", "JOINTS_0 has no WEIGHTS_0 beside it");
}

TEST(GltfSkinErrors, UnnormalizedIntegerWeightsAreRefused) {
  GltfBuilder b = skinned(three_joints, full_weights);
  b.doc()["accessors"][b.doc()["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"].get<int>()].erase("normalized");
  expect_refused(b, "/meshes/0/primitives/0/attributes/WEIGHTS_0", "integer weights must be normalized");
}

TEST(GltfSkinErrors, NegativeWeightsAreRefused) {
  GltfBuilder b = skinned(three_joints, full_weights);
  b.doc()["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] =
      b.add_attribute(std::vector<float>{1, 0, 0, 0, 1.5f, -0.5f, 0, 0, 1, 0, 0, 0}, test::gl_float, "VEC4");
  expect_refused(b, "/meshes/0/primitives/0/attributes/WEIGHTS_0", "the weight of vertex 1 is negative");
}

TEST(GltfSkinErrors, AJointThatIsNotANodeIsNamed) {
  GltfBuilder b = skinned(three_joints, full_weights);
  b.doc()["skins"][0]["joints"][1] = 17;
  expect_refused(b, "/skins/0/joints/1", "node 17 does not exist");
}

TEST(GltfSkinErrors, AJointIndexPastTheSkinIsNamed) {
  expect_refused(skinned(three_joints, full_weights, 2), "/meshes/0/primitives/0/attributes/JOINTS_0",
                 "joint 2 is not one of the skin's 2 joints");
}

TEST(GltfSkinErrors, TooFewInverseBindMatricesAreRefused) {
  GltfBuilder b = skinned(three_joints, full_weights);
  std::vector<float> identity(32, 0.0f);
  for (int m = 0; m < 2; ++m)
    for (int i = 0; i < 4; ++i) identity[std::size_t(16 * m + 5 * i)] = 1.0f;
  b.doc()["skins"][0]["inverseBindMatrices"] = b.add_values(identity, test::gl_float, "MAT4");
  expect_refused(b, "/skins/0/inverseBindMatrices", "2 matrices for 3 joints");
}

TEST(GltfSkinErrors, MoreJointsThanFacetSkinsAreUnsupported) {
  GltfBuilder b = skinned(three_joints, full_weights, max_mesh_joints + 1);
  expect_refused(b, "/skins/0/joints", "1025 joints; facet skins with at most 1024", ErrorCode::unsupported);
}

TEST(GltfSkins, JointsWeightsAndIdentityInverseBindMatrices) {
  GltfBuilder b = skinned(three_joints, {255, 0, 0, 0, 0, 255, 0, 0, 0, 0, 0, 0});
  b.doc()["skins"][0]["skeleton"] = 1;
  b.doc()["skins"][0]["name"] = "rig";
  Result<LoadedScene> loaded = load(b, Validity::invalid);  // the spec forbids all-zero weights
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  ASSERT_EQ(scene.skins.size(), 1u);
  EXPECT_EQ(scene.skins[0].name, "rig");
  EXPECT_EQ(scene.skins[0].joints, (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(scene.skins[0].skeleton, 1u);
  ASSERT_EQ(scene.skins[0].inverse_bind_matrices.size(), 3u);
  for (const glm::mat4& m : scene.skins[0].inverse_bind_matrices) EXPECT_EQ(m, glm::mat4(1.0f));
  EXPECT_EQ(scene.nodes[0].skin, 0u);
  const MeshData& d = scene.meshes[0].primitives[0].data;
  EXPECT_EQ(d.joints, three_joints);
  // 255 is 1; the third vertex's weights are all 0: weight 1 on its first joint (2).
  EXPECT_EQ(d.weights, (std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}));
  EXPECT_EQ(d.joint_count, 3u);
  EXPECT_TRUE(
      any_contains(loaded->warnings, "/meshes/0/primitives/0/attributes/WEIGHTS_0: 1 vertices have all weights 0"))
      << joined(loaded->warnings);
  test::expect_scene_invariants(*loaded);
}

TEST(GltfSkins, InverseBindMatricesAreColumnMajor) {
  GltfBuilder b = skinned(three_joints, full_weights);
  std::vector<float> matrices(48, 0.0f);
  for (int m = 0; m < 3; ++m) {
    for (int i = 0; i < 4; ++i) matrices[std::size_t(16 * m + 5 * i)] = 1.0f;
    matrices[std::size_t(16 * m + 12)] = float(m + 1);  // translation x
  }
  b.doc()["skins"][0]["inverseBindMatrices"] = b.add_values(matrices, test::gl_float, "MAT4");
  Result<LoadedScene> loaded = load(b, Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  for (int m = 0; m < 3; ++m)
    EXPECT_EQ(loaded->scene.skins[0].inverse_bind_matrices[std::size_t(m)][3][0], float(m + 1));
}

TEST(GltfSkins, UnevenWeightsAreRenormalized) {
  Result<LoadedScene> loaded =
      load(skinned(three_joints, {255, 0, 0, 0, 51, 51, 0, 0, 255, 0, 0, 0}), Validity::invalid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = loaded->scene.meshes[0].primitives[0].data;
  EXPECT_EQ(d.weights[4], 0.5f);
  EXPECT_EQ(d.weights[5], 0.5f);
  EXPECT_TRUE(any_contains(loaded->warnings, "1 vertices' weights do not sum to 1; renormalized"))
      << joined(loaded->warnings);
}

// Two sets: each vertex keeps its four largest weights (ties: the earlier
// slot), renormalized, the fifth and later dropped.
TEST(GltfSkins, TwoJointSetsMergeIntoTheFourLargest) {
  GltfBuilder b = skinned(three_joints, full_weights, 8);
  json& attributes = b.doc()["meshes"][0]["primitives"][0]["attributes"];
  attributes["JOINTS_0"] =
      b.add_attribute(std::vector<std::uint8_t>{0, 1, 2, 3, 0, 1, 2, 3, 7, 0, 0, 0}, test::gl_unsigned_byte, "VEC4");
  attributes["WEIGHTS_0"] = b.add_attribute(
      std::vector<float>{0.5f, 0.125f, 0.0625f, 0.0625f, 0, 0, 0, 0, 0.5f, 0, 0, 0}, test::gl_float, "VEC4");
  attributes["JOINTS_1"] =
      b.add_attribute(std::vector<std::uint16_t>{4, 5, 6, 7, 4, 5, 6, 7, 6, 0, 0, 0}, test::gl_unsigned_short, "VEC4");
  attributes["WEIGHTS_1"] =
      b.add_attribute(std::vector<float>{0.25f, 0, 0, 0, 0, 0.75f, 0.25f, 0, 0.5f, 0, 0, 0}, test::gl_float, "VEC4");
  Result<LoadedScene> loaded = load(b, Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = loaded->scene.meshes[0].primitives[0].data;
  const float kept = 0.5f + 0.25f + 0.125f + 0.0625f;
  EXPECT_EQ(d.joints, (std::vector<std::uint16_t>{0, 4, 1, 2, 5, 6, 0, 0, 7, 6, 0, 0}));
  const std::vector<float> expected = {
      0.5f / kept, 0.25f / kept, 0.125f / kept, 0.0625f / kept, 0.75f, 0.25f, 0, 0, 0.5f, 0.5f, 0, 0};
  ASSERT_EQ(d.weights.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(d.weights[i], expected[i]) << "weight " << i;
  EXPECT_EQ(d.joint_count, 8u);
  EXPECT_TRUE(any_contains(loaded->warnings, "/meshes/0/primitives/0/attributes: 2 sets of JOINTS_n/WEIGHTS_n"))
      << joined(loaded->warnings);
  test::expect_scene_invariants(*loaded);
}

TEST(GltfSkins, ASkinOnANodeWithoutAMeshIsIgnored) {
  GltfBuilder b = skinned(three_joints, full_weights);
  b.doc()["nodes"][1]["skin"] = 0;
  Result<LoadedScene> loaded = load(b, Validity::invalid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->scene.nodes[1].skin, scene_no_index);
  EXPECT_TRUE(any_contains(loaded->warnings, "test.gltf: /nodes/1/skin: a skin on a node without a mesh"))
      << joined(loaded->warnings);
}

// Flat normals de-index the mesh: joints, weights and morph displacements go
// with their vertices.
TEST(GltfSkins, FlatMeshesKeepTheirJointsWeightsAndTargets) {
  GltfBuilder b = skinned(three_joints, full_weights);
  json& primitive = b.doc()["meshes"][0]["primitives"][0];
  primitive["attributes"].erase("NORMAL");
  primitive["indices"] = b.add_indices({2, 0, 1}, test::gl_unsigned_short);
  primitive["targets"] = {{{"POSITION", b.add_values(std::vector<float>{0, 0, 1, 0, 0, 2, 0, 0, 3}, test::gl_float,
                                                     "VEC3", false, test::gl_array_buffer)}}};
  Result<LoadedScene> loaded = load(b, Validity::valid);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = loaded->scene.meshes[0].primitives[0].data;
  ASSERT_EQ(d.vertex_count(), 3u);
  EXPECT_EQ(d.joints, (std::vector<std::uint16_t>{2, 0, 0, 0, 0, 1, 0, 0, 1, 2, 0, 0}));
  EXPECT_EQ(d.weights, (std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}));
  ASSERT_EQ(d.morph_targets.size(), 1u);
  EXPECT_EQ(d.morph_targets[0].positions, (std::vector<float>{0, 0, 3, 0, 0, 1, 0, 0, 2}));
  test::expect_scene_invariants(*loaded);
}

// ---- validate_scene on scenes built by hand -------------------------------------------

// One skinned, morphed triangle on node 0, joints nodes 1 and 2, an animation of node 1.
Scene deformed_scene() {
  Scene scene;
  ScenePrimitive p;
  p.data.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  p.data.joints = {0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
  p.data.weights = {0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  p.data.joint_count = 2;
  p.data.morph_targets.push_back({std::vector<float>(9, 1.0f), {}});
  p.bounds = aabb_of_points(p.data.positions.data(), 3);
  scene.meshes.push_back({"tri", {p}, {0.5f}});
  scene.nodes.resize(3);
  scene.nodes[0].mesh = 0;
  scene.nodes[0].skin = 0;
  scene.nodes[0].weights = {0.5f};
  scene.skins.push_back({"rig", {1, 2}, {glm::mat4(1.0f), glm::mat4(1.0f)}, scene_no_index});
  AnimationClip clip;
  clip.samplers.push_back({{0, 48000}, {0, 0, 0, 1, 1, 1}, 3, Interpolation::linear});
  clip.channels.push_back({1, AnimationPath::translation, 0});
  clip.duration = 48000;
  scene.animations.push_back(clip);
  scene.scenes.push_back({"main", {0, 1, 2}});
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  return scene;
}

void expect_invalid(const Scene& scene, const std::string& why) {
  const Status s = validate_scene(scene);
  ASSERT_FALSE(s.ok()) << "valid, expected: " << why;
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_TRUE(contains(s.message(), why)) << s.message();
}

TEST(ValidateSceneDeformation, TheHandBuiltSceneIsValid) {
  const Status s = validate_scene(deformed_scene());
  EXPECT_TRUE(s.ok()) << s.message();
}

TEST(ValidateSceneDeformation, ANodesSkinMustExist) {
  Scene scene = deformed_scene();
  scene.nodes[0].skin = 3;
  expect_invalid(scene, "node 0: skin 3 is not a skin");
}

TEST(ValidateSceneDeformation, SkinJointsMustBeNodes) {
  Scene scene = deformed_scene();
  scene.skins[0].joints[1] = 9;
  expect_invalid(scene, "skin 0: joint 1 is node 9, which is not a node");
}

TEST(ValidateSceneDeformation, OneInverseBindMatrixAJoint) {
  Scene scene = deformed_scene();
  scene.skins[0].inverse_bind_matrices.pop_back();
  expect_invalid(scene, "skin 0: 1 inverse bind matrices for 2 joints");
}

TEST(ValidateSceneDeformation, TheSkinCoversTheMeshsJoints) {
  Scene scene = deformed_scene();
  scene.skins[0].joints.pop_back();
  scene.skins[0].inverse_bind_matrices.pop_back();
  expect_invalid(scene, "node 0: mesh 0 primitive 0 indexes 2 joints, skin 0 has 1");
}

TEST(ValidateSceneDeformation, NodeWeightsOneATarget) {
  Scene scene = deformed_scene();
  scene.nodes[0].weights = {0.5f, 0.5f};
  expect_invalid(scene, "node 0: 2 morph weights for the 1 targets of mesh 0");
}

TEST(ValidateSceneDeformation, AnimationsAreValidated) {
  Scene scene = deformed_scene();
  scene.animations[0].samplers[0].values.pop_back();
  expect_invalid(scene, "animation 0: ");
}

}  // namespace
}  // namespace facet
