// The public glTF corpus (FACET_GLTF_CORPUS): every sample model, asset-generator
// model and tinygltf test input loads, except the files in the expected-refusal
// table, which are refused with the code and reason given; what loads satisfies
// the scene invariants (scene_checks.h). Then spot checks with answers read off
// the files themselves: counts, sparse substitution, primitive modes, quantized
// attributes, cameras, scenes, samplers and node transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <nlohmann/json.hpp>

#include "runtime/assets/gltf/gltf_loader.h"
#include "tests/gltf/corpus_files.h"
#include "tests/gltf/scene_checks.h"

namespace facet {
namespace {

using test::corpus_dir;

struct ExpectedRefusal {
  ErrorCode code;
  const char* reason;  // a substring of the message
};

// Files of the corpus that are meant to be refused, and why.
const std::map<std::string, ExpectedRefusal>& expected_refusals() {
  static const std::map<std::string, ExpectedRefusal> table = {
      // Draco compression is required by the file and facet has no decoder.
      {"sample-assets/Box/glTF-Draco/Box.gltf", {ErrorCode::unsupported, "KHR_draco_mesh_compression"}},
      // tinygltf's own bounds-checking inputs: each names something that does not exist.
      {"tinygltf-models/BoundsChecking/integer-out-of-bounds.gltf", {ErrorCode::bad_format, "byteLength"}},
      {"tinygltf-models/BoundsChecking/invalid-buffer-index.gltf", {ErrorCode::bad_format, "buffer \"1\""}},
      {"tinygltf-models/BoundsChecking/invalid-buffer-view-index.gltf",
       {ErrorCode::bad_format, "/accessors/0/bufferView: 1 is not a buffer view"}},
      {"tinygltf-models/BoundsChecking/invalid-primitive-indices.gltf",
       {ErrorCode::bad_format, "/meshes/0/primitives/0/indices"}},
  };
  return table;
}

Result<LoadedScene> load_corpus(const std::string& relative, const GltfLoadOptions& options = {}) {
  return load_gltf(corpus_dir() + "/" + relative, options);
}

// ---- every file -------------------------------------------------------------

class CorpusFile : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusFile, LoadsOrIsRefusedAsExpected) {
  if (GetParam() == test::kCorpusMissing) GTEST_SKIP() << "glTF corpus not found at " << corpus_dir();
  Result<LoadedScene> loaded = load_corpus(GetParam());
  const auto refusal = expected_refusals().find(GetParam());
  if (refusal != expected_refusals().end()) {
    ASSERT_FALSE(loaded.ok()) << "expected a refusal";
    EXPECT_EQ(loaded.code(), refusal->second.code) << loaded.error().message;
    EXPECT_NE(loaded.error().message.find(refusal->second.reason), std::string::npos) << loaded.error().message;
    return;
  }
  ASSERT_TRUE(loaded.ok()) << error_code_name(loaded.code()) << ": " << loaded.error().message;
  test::expect_scene_invariants(*loaded);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, CorpusFile,
    ::testing::ValuesIn(test::corpus_files({"sample-assets", "asset-generator", "tinygltf-models"}, {".gltf", ".glb"})),
    [](const ::testing::TestParamInfo<std::string>& info) { return test::test_name_for(info.param); });

TEST(CorpusTable, EveryExpectedRefusalIsACorpusFile) {
  if (!test::corpus_available()) GTEST_SKIP() << "glTF corpus not found at " << corpus_dir();
  for (const auto& [file, refusal] : expected_refusals())
    EXPECT_TRUE(std::ifstream(corpus_dir() + "/" + file).good()) << file << " is not in the corpus";
}

// ---- spot checks --------------------------------------------------------------

class CorpusSpotCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::corpus_available()) GTEST_SKIP() << "glTF corpus not found at " << corpus_dir();
  }
  static nlohmann::json json_of(const std::string& relative) {
    std::ifstream in(corpus_dir() + "/" + relative);
    return nlohmann::json::parse(in);
  }
};

TEST_F(CorpusSpotCheck, BoxHasTwoNodesOneMeshAnd36SixteenBitIndices) {
  for (const char* file : {"sample-assets/Box/glTF/Box.gltf", "sample-assets/Box/glTF-Binary/Box.glb",
                           "sample-assets/Box/glTF-Embedded/Box.gltf"}) {
    SCOPED_TRACE(file);
    Result<LoadedScene> loaded = load_corpus(file);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const Scene& scene = loaded->scene;
    EXPECT_EQ(scene.nodes.size(), 2u);
    ASSERT_EQ(scene.meshes.size(), 1u);
    ASSERT_EQ(scene.meshes[0].primitives.size(), 1u);
    const MeshData& d = scene.meshes[0].primitives[0].data;
    EXPECT_EQ(d.vertex_count(), 24u);
    EXPECT_EQ(d.indices16.size(), 36u);
    EXPECT_TRUE(d.indices32.empty());
    EXPECT_EQ(d.normals.size(), 72u);
    EXPECT_EQ(d.topology, PrimitiveTopology::triangles);
    // The accessor's min and max.
    EXPECT_EQ(scene.meshes[0].primitives[0].bounds.min, glm::vec3(-0.5f));
    EXPECT_EQ(scene.meshes[0].primitives[0].bounds.max, glm::vec3(0.5f));
    EXPECT_EQ(loaded->memory.index_bytes, 72u);
    EXPECT_EQ(loaded->memory.vertex_bytes, 2u * 72u * 4u);
  }
}

// SimpleSparseAccessor: 14 positions on two rows, (i, 0, 0) and (i - 7, 1, 0);
// the sparse part moves vertices 8, 10 and 12 up to (1, 2), (3, 3), (5, 4) (the
// file's buffer views 2 and 3). Without normals the 12 triangles are made flat,
// so vertex k is the position that index k names.
TEST_F(CorpusSpotCheck, SimpleSparseAccessorPositionsAreSubstituted) {
  for (const char* file : {"sample-assets/SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf",
                           "sample-assets/SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf"}) {
    SCOPED_TRACE(file);
    Result<LoadedScene> loaded = load_corpus(file);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const MeshData& d = loaded->scene.meshes.at(0).primitives.at(0).data;
    std::vector<glm::vec3> base;
    for (int i = 0; i < 7; ++i) base.emplace_back(float(i), 0.0f, 0.0f);
    for (int i = 0; i < 7; ++i) base.emplace_back(float(i), 1.0f, 0.0f);
    base[8] = {1, 2, 0};
    base[10] = {3, 3, 0};
    base[12] = {5, 4, 0};
    const std::uint32_t indices[36] = {0, 8,  7,  0, 1, 8,  1, 9,  8,  1, 2, 9,  2, 10, 9,  2, 3, 10,
                                       3, 11, 10, 3, 4, 11, 4, 12, 11, 4, 5, 12, 5, 13, 12, 5, 6, 13};
    ASSERT_EQ(d.vertex_count(), 36u);
    EXPECT_EQ(d.element_count(), 36u);
    for (std::uint32_t k = 0; k < 36; ++k) {
      const glm::vec3 p(d.positions[3 * k], d.positions[3 * k + 1], d.positions[3 * k + 2]);
      EXPECT_EQ(p, base[indices[k]]) << "vertex " << k << " (index " << indices[k] << ")";
    }
    EXPECT_EQ(loaded->scene.meshes[0].primitives[0].bounds.max, glm::vec3(6, 4, 0));
  }
}

// MeshPrimitiveModes: 7 positions per mesh; index counts 7, 12, 7, 7, 18, 6, 8 for
// POINTS, LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN.
// Expanded: a loop of n is n lines, a strip of n is n - 1 lines or n - 2
// triangles, a fan of n is n - 2 triangles.
TEST_F(CorpusSpotCheck, MeshPrimitiveModesAreExpandedToLists) {
  const nlohmann::json doc = json_of("sample-assets/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf");
  Result<LoadedScene> loaded = load_corpus("sample-assets/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  ASSERT_EQ(scene.meshes.size(), 7u);
  struct Expected {
    int mode;
    PrimitiveTopology topology;
    std::uint32_t index_count, elements;
  };
  const Expected expected[7] = {{0, PrimitiveTopology::points, 7, 7},       {1, PrimitiveTopology::lines, 12, 12},
                                {2, PrimitiveTopology::lines, 7, 2 * 7},    {3, PrimitiveTopology::lines, 7, 2 * 6},
                                {4, PrimitiveTopology::triangles, 18, 18},  {5, PrimitiveTopology::triangles, 6, 3 * 4},
                                {6, PrimitiveTopology::triangles, 8, 3 * 6}};
  for (int m = 0; m < 7; ++m) {
    SCOPED_TRACE("mesh " + std::to_string(m));
    const nlohmann::json& primitive = doc["meshes"][m]["primitives"][0];
    ASSERT_EQ(primitive["mode"].get<int>(), expected[m].mode);
    ASSERT_EQ(doc["accessors"][primitive["indices"].get<int>()]["count"].get<std::uint32_t>(), expected[m].index_count);
    ASSERT_EQ(scene.meshes[m].primitives.size(), 1u);
    const MeshData& d = scene.meshes[m].primitives[0].data;
    EXPECT_EQ(d.topology, expected[m].topology);
    EXPECT_EQ(d.element_count(), expected[m].elements);
  }
}

// The line loop is a chain, each line starting where the last ended, and its
// last line closes back to the first vertex.
TEST_F(CorpusSpotCheck, MeshPrimitiveModesLineLoopCloses) {
  Result<LoadedScene> loaded = load_corpus("sample-assets/MeshPrimitiveModes/glTF-Embedded/MeshPrimitiveModes.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& loop = loaded->scene.meshes.at(2).primitives.at(0).data;
  ASSERT_EQ(loop.element_count(), 14u);
  for (std::uint32_t k = 1; k + 1 < 14; k += 2) EXPECT_EQ(loop.index(k), loop.index(k + 1)) << k;
  EXPECT_EQ(loop.index(13), loop.index(0));
}

// Duck quantized (KHR_mesh_quantization: unsigned short positions, dequantized by
// its node's scale and translation) against the float Duck, in world space: the
// same 2399 vertices (in another order), each within half a quantization step.
TEST_F(CorpusSpotCheck, QuantizedDuckMatchesTheFloatDuckWithinHalfAStep) {
  Result<LoadedScene> quantized = load_corpus("sample-assets/Duck/glTF-Quantized/Duck.gltf");
  Result<LoadedScene> plain = load_corpus("sample-assets/Duck/glTF/Duck.gltf");
  ASSERT_TRUE(quantized.ok()) << quantized.error().message;
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  auto world_positions = [](const Scene& scene) {
    std::vector<glm::vec3> out;
    for (const SceneNode& node : scene.nodes) {
      if (node.mesh == scene_no_index) continue;
      const MeshData& d = scene.meshes[node.mesh].primitives.at(0).data;
      for (std::uint32_t v = 0; v < d.vertex_count(); ++v)
        out.emplace_back(node.world * glm::vec4(d.positions[3 * v], d.positions[3 * v + 1], d.positions[3 * v + 2], 1));
    }
    return out;
  };
  const std::vector<glm::vec3> q = world_positions(quantized->scene), p = world_positions(plain->scene);
  ASSERT_EQ(q.size(), 2399u);
  ASSERT_EQ(p.size(), 2399u);
  EXPECT_EQ(quantized->scene.meshes[0].primitives[0].data.element_count(), 12636u);
  const float step = 0.000101006161f;  // the quantized node's scale
  auto farthest_nearest = [](const std::vector<glm::vec3>& from, const std::vector<glm::vec3>& to) {
    float worst = 0;
    for (const glm::vec3& a : from) {
      float best = INFINITY;
      for (const glm::vec3& b : to)
        best = std::min(best, std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)}));
      worst = std::max(worst, best);
    }
    return worst;
  };
  EXPECT_LE(farthest_nearest(q, p), 0.5f * step + 1e-6f);
  EXPECT_LE(farthest_nearest(p, q), 0.5f * step + 1e-6f);
}

TEST_F(CorpusSpotCheck, TriangleWithoutIndicesDrawsThreeVerticesUnindexed) {
  Result<LoadedScene> loaded = load_corpus("sample-assets/TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = loaded->scene.meshes.at(0).primitives.at(0).data;
  EXPECT_EQ(d.vertex_count(), 3u);
  EXPECT_EQ(d.element_count(), 3u);
  EXPECT_TRUE(d.indices16.empty());
  EXPECT_TRUE(d.indices32.empty());
  const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  EXPECT_EQ(d.positions, positions);
  // No normals in the file: the face normal, +Z for this counter-clockwise triangle.
  const std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  EXPECT_EQ(d.normals, normals);
}

TEST_F(CorpusSpotCheck, CamerasHaveTheFilesValues) {
  Result<LoadedScene> loaded = load_corpus("sample-assets/Cameras/glTF/Cameras.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  ASSERT_EQ(scene.cameras.size(), 2u);
  const SceneCamera& p = scene.cameras[0];
  EXPECT_EQ(p.type, CameraType::perspective);
  EXPECT_FLOAT_EQ(p.aspect_ratio, 1.0f);
  EXPECT_FLOAT_EQ(p.yfov, 0.7f);
  EXPECT_FLOAT_EQ(p.znear, 0.01f);
  EXPECT_FLOAT_EQ(p.zfar, 100.0f);
  const SceneCamera& o = scene.cameras[1];
  EXPECT_EQ(o.type, CameraType::orthographic);
  EXPECT_FLOAT_EQ(o.xmag, 1.0f);
  EXPECT_FLOAT_EQ(o.ymag, 1.0f);
  EXPECT_FLOAT_EQ(o.znear, 0.01f);
  EXPECT_FLOAT_EQ(o.zfar, 100.0f);
  ASSERT_EQ(scene.nodes.size(), 3u);
  EXPECT_EQ(scene.nodes[1].camera, 0u);
  EXPECT_EQ(scene.nodes[2].camera, 1u);
  EXPECT_EQ(scene.nodes[1].world[3], glm::vec4(0.5f, 0.5f, 3.0f, 1.0f));
}

TEST_F(CorpusSpotCheck, MultipleScenesKeepsBothAndTheDefault) {
  Result<LoadedScene> loaded = load_corpus("sample-assets/MultipleScenes/glTF/MultipleScenes.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  ASSERT_EQ(scene.scenes.size(), 2u);
  EXPECT_EQ(scene.default_scene, 1u);  // "scene": 1
  EXPECT_EQ(scene.scenes[0].nodes, std::vector<std::uint32_t>{0});
  EXPECT_EQ(scene.scenes[1].nodes, std::vector<std::uint32_t>{1});
}

TEST_F(CorpusSpotCheck, TextureSettingsTestSamplersWrapAsTheFileSays) {
  const char* file = "sample-assets/TextureSettingsTest/glTF/TextureSettingsTest.gltf";
  const nlohmann::json doc = json_of(file);
  Result<LoadedScene> loaded = load_corpus(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  const std::map<int, TextureWrapMode> modes = {{10497, TextureWrapMode::repeat},
                                                {33071, TextureWrapMode::clamp_to_edge},
                                                {33648, TextureWrapMode::mirrored_repeat}};
  ASSERT_EQ(doc["samplers"].size(), 5u);
  ASSERT_EQ(scene.samplers.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    SCOPED_TRACE("sampler " + std::to_string(i));
    EXPECT_EQ(scene.samplers[i].wrap_s, modes.at(doc["samplers"][i]["wrapS"].get<int>()));
    EXPECT_EQ(scene.samplers[i].wrap_t, modes.at(doc["samplers"][i]["wrapT"].get<int>()));
    // magFilter LINEAR and minFilter NEAREST_MIPMAP_LINEAR (9986) throughout.
    ASSERT_EQ(doc["samplers"][i]["magFilter"].get<int>(), 9729);
    ASSERT_EQ(doc["samplers"][i]["minFilter"].get<int>(), 9986);
    EXPECT_EQ(scene.samplers[i].mag_filter, TextureFilter::linear);
    EXPECT_EQ(scene.samplers[i].min_filter, TextureFilter::nearest);
    EXPECT_EQ(scene.samplers[i].mipmap_filter, MipmapFilter::linear);
  }
  // Sampler 1 is RepeatSClampTSampler, sampler 4 RepeatTMirrorSSampler.
  EXPECT_EQ(scene.samplers[1].wrap_t, TextureWrapMode::clamp_to_edge);
  EXPECT_EQ(scene.samplers[4].wrap_s, TextureWrapMode::mirrored_repeat);
  ASSERT_EQ(scene.textures.size(), doc["textures"].size());
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    EXPECT_EQ(scene.textures[i].sampler, doc["textures"][i]["sampler"].get<std::uint32_t>());
    EXPECT_EQ(scene.textures[i].image, doc["textures"][i]["source"].get<std::uint32_t>());
  }
}

// OrientationTest: each arrow node's world matrix (the nodes are roots) against
// T * R * S worked out here from the file's numbers, the rotation as a turn about
// one axis by 2 atan2(q_axis, q_w).
glm::mat4 axis_turn(int axis, float q_axis, float q_w) {
  const double angle = 2.0 * std::atan2(double(q_axis), double(q_w));
  const float c = float(std::cos(angle)), s = float(std::sin(angle));
  glm::mat4 r(1.0f);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane the turn moves: y-z, z-x or x-y
  r[i][i] = c, r[i][j] = s, r[j][i] = -s, r[j][j] = c;
  return r;
}

glm::mat4 trs(glm::vec3 t, const glm::mat4& r, glm::vec3 s) {
  glm::mat4 m = r;
  for (int c = 0; c < 3; ++c) m[c] *= s[c];
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

TEST_F(CorpusSpotCheck, OrientationTestWorldMatricesAreTRS) {
  const char* file = "sample-assets/OrientationTest/glTF/OrientationTest.gltf";
  Result<LoadedScene> loaded = load_corpus(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  ASSERT_EQ(scene.nodes.size(), 13u);
  struct Case {
    std::uint32_t node;
    const char* name;
    glm::mat4 expected;
  };
  const Case cases[] = {
      {0, "ArrowX1",
       trs({5, 0, 0}, axis_turn(0, -0.30070576071739197f, 0.9537169933319092f),
           {1, 0.9999999403953552f, 0.9999999403953552f})},
      {2, "ArrowY1", trs({0, 5, 0}, axis_turn(1, -0.5735764503479004f, 0.8191520571708679f), {1, 1, 1})},
      {4, "ArrowZ1",
       trs({0, 0, 5}, axis_turn(2, 0.13052621483802795f, 0.9914449453353882f),
           {0.9999999403953552f, 0.9999999403953552f, 1})},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ASSERT_EQ(scene.nodes[c.node].name, c.name);
    EXPECT_EQ(scene.nodes[c.node].parent, scene_no_index);
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row)
        EXPECT_NEAR(scene.nodes[c.node].world[col][row], c.expected[col][row], 2e-6f) << col << "," << row;
  }
  // Matrix nodes keep the file's matrix (column-major).
  const nlohmann::json doc = json_of(file);
  for (std::uint32_t n : {1u, 3u, 5u}) {
    SCOPED_TRACE(scene.nodes[n].name);
    const std::vector<float> m = doc["nodes"][n]["matrix"].get<std::vector<float>>();
    EXPECT_EQ(scene.nodes[n].world, glm::make_mat4(m.data()));
  }
}

}  // namespace
}  // namespace facet
