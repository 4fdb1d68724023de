// The glTF loader on hostile files (issue 20), built in code: offsets and
// lengths that wrap 64-bit sums in every structure that reads a buffer
// (accessors, buffer views, sparse indices and values, images, GLB chunks),
// JSON and node hierarchies nested deep enough to overflow a recursive walk,
// cycles, versions that do not fit an int, strips and fans that expand past the
// memory budget, many large particle emitters. Each is refused with its error
// code and a message naming the file and what is wrong, or loads; the
// neighbours of each limit (one byte less, one level less) load.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/particles/scene_particles.h"
#include "tests/gltf/gltf_builder.h"
#include "tests/gltf/scene_checks.h"

namespace facet {
namespace {

using nlohmann::json;
using test::contains;
using test::GltfBuilder;
using test::joined;
using test::load_text;

constexpr std::uint64_t near_2_64 = 0xFFFFFFFFFFFFFFF0u;  // a multiple of 4 that wraps any small sum
// The same below 2^32, the largest size a file may give (gltf_json_types.h):
// it wraps a small sum on a CPU whose size_t has 32 bits.
constexpr std::uint64_t near_2_32 = 0xFFFFFFF0u;
constexpr const char* not_a_size = "is not a whole number from 0 to 4294967295";

// Expects `loaded` refused with `code` and a message holding each of `parts`.
void expect_refused(const Result<LoadedScene>& loaded, ErrorCode code, const std::vector<std::string>& parts) {
  ASSERT_FALSE(loaded.ok()) << "loaded, expected " << error_code_name(code) << " naming " << parts.front();
  EXPECT_EQ(loaded.code(), code) << loaded.error().message;
  for (const std::string& part : parts) EXPECT_TRUE(contains(loaded.error().message, part)) << loaded.error().message;
}

// One triangle: POSITION in view 0 (36 bytes), on node 0.
GltfBuilder triangle() {
  GltfBuilder b;
  b.add_node({{"mesh", b.add_mesh({{"attributes", {{"POSITION", b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0})}}}})}});
  return b;
}

// The document and its buffer as a GLB: JSON chunk (space padded), BIN chunk.
// The buffer's byteLength is the BIN data's unless `byte_length` says another.
std::vector<std::uint8_t> glb_of(GltfBuilder b, std::size_t byte_length = 0) {
  json doc = b.doc();
  doc["buffers"] = json::array({{{"byteLength", byte_length != 0 ? byte_length : b.buffer().size()}}});
  std::string text = doc.dump();
  while (text.size() % 4 != 0) text += ' ';
  std::vector<std::uint8_t> bin = b.buffer();
  while (bin.size() % 4 != 0) bin.push_back(0);
  std::vector<std::uint8_t> out;
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
  };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(std::uint32_t(12 + 8 + text.size() + 8 + bin.size()));
  u32(std::uint32_t(text.size()));
  u32(0x4E4F534A);
  for (char c : text) out.push_back(std::uint8_t(c));
  u32(std::uint32_t(bin.size()));
  u32(0x004E4942);
  for (std::uint8_t byte : bin) out.push_back(byte);
  return out;
}

Result<LoadedScene> load_glb(const std::vector<std::uint8_t>& bytes, const GltfLoadOptions& options = {}) {
  return load_gltf_from_memory(bytes.data(), bytes.size(), "test.glb", "", options);
}

// ---- offsets that wrap ----------------------------------------------------------

TEST(HostileOffsets, AccessorByteOffsetNear2To64IsRefusedInGltfAndGlb) {
  GltfBuilder b = triangle();
  b.doc()["accessors"][0]["byteOffset"] = near_2_64;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /accessors/0/byteOffset", not_a_size});
  expect_refused(load_glb(glb_of(b)), ErrorCode::bad_format, {"test.glb: /accessors/0/byteOffset", not_a_size});
  b.doc()["accessors"][0]["byteOffset"] = near_2_32;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /accessors/0", "run past the end"});
  expect_refused(load_glb(glb_of(b)), ErrorCode::bad_format, {"test.glb: /accessors/0", "run past the end"});
}

TEST(HostileOffsets, AccessorRangeOneByteShortIsRefusedAndExactFitLoads) {
  GltfBuilder b = triangle();
  b.doc()["bufferViews"][0]["byteLength"] = 35;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /accessors/0", "buffer view 0 (35 bytes)"});
  b.doc()["bufferViews"][0]["byteLength"] = 36;
  EXPECT_TRUE(load_text(b.text()).ok());
}

TEST(HostileOffsets, BufferViewByteOffsetNear2To64IsRefusedInGltfAndGlb) {
  GltfBuilder b = triangle();
  b.doc()["bufferViews"][0]["byteOffset"] = near_2_64;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /bufferViews/0/byteOffset", not_a_size});
  expect_refused(load_glb(glb_of(b)), ErrorCode::bad_format, {"test.glb: /bufferViews/0/byteOffset", not_a_size});
  b.doc()["bufferViews"][0]["byteOffset"] = near_2_32;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /bufferViews/0/byteLength", "past the end"});
  expect_refused(load_glb(glb_of(b)), ErrorCode::bad_format, {"test.glb: /bufferViews/0/byteLength", "past the end"});
}

TEST(HostileOffsets, BufferViewOneBytePastItsBufferIsRefused) {
  GltfBuilder b = triangle();
  b.doc()["bufferViews"][0]["byteOffset"] = 1;  // 36 bytes from 1 in a 36-byte buffer
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"/bufferViews/0/byteLength", "buffer 0 (36 bytes)"});
}

TEST(HostileOffsets, BufferViewByteLengthNear2To64IsRefused) {
  GltfBuilder b = triangle();
  b.doc()["bufferViews"][0]["byteLength"] = near_2_64;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /bufferViews/0/byteLength"});
}

// A sparse POSITION: one substitution, its index and its value in views of
// their own, at `index_offset` and `value_offset`.
GltfBuilder sparse_triangle(std::int64_t index_offset, std::int64_t value_offset) {
  GltfBuilder b = triangle();
  const int indices = b.add_view(std::vector<std::uint32_t>{1});
  const int values = b.add_view(std::vector<float>{2, 0, 0});
  b.doc()["accessors"][0]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", indices}, {"byteOffset", index_offset}, {"componentType", test::gl_unsigned_int}}},
      {"values", {{"bufferView", values}, {"byteOffset", value_offset}}}};
  return b;
}

TEST(HostileOffsets, SparseIndicesAndValuesOffsetsPastTheirViewsAreRefused) {
  EXPECT_TRUE(load_text(sparse_triangle(0, 0).text()).ok());
  expect_refused(load_text(sparse_triangle(4, 0).text()), ErrorCode::bad_format,
                 {"test.gltf: /accessors/0/sparse/indices", "run past the end of buffer view 1"});
  expect_refused(load_text(sparse_triangle(0, 4).text()), ErrorCode::bad_format,
                 {"test.gltf: /accessors/0/sparse/values", "run past the end of buffer view 2"});
  expect_refused(load_text(sparse_triangle(2147483644, 0).text()), ErrorCode::bad_format,
                 {"/accessors/0/sparse/indices"});
  expect_refused(load_text(sparse_triangle(0, 2147483644).text()), ErrorCode::bad_format,
                 {"/accessors/0/sparse/values"});
}

TEST(HostileOffsets, SparseCountZeroAndAboveTheAccessorsAreRefused) {
  GltfBuilder b = sparse_triangle(0, 0);
  b.doc()["accessors"][0]["sparse"]["count"] = 0;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"/accessors/0/sparse/count", "not in 1..3"});
  b.doc()["accessors"][0]["sparse"]["count"] = 4;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"/accessors/0/sparse/count", "not in 1..3"});
}

TEST(HostileOffsets, ImageBufferViewNear2To64IsRefused) {
  GltfBuilder b = triangle();
  const int view = b.add_view(std::vector<std::uint8_t>{0x89, 'P', 'N', 'G'});
  b.doc()["bufferViews"][view]["byteOffset"] = near_2_64;
  b.doc()["images"] = json::array({{{"bufferView", view}, {"mimeType", "image/png"}}});
  expect_refused(load_text(b.text()), ErrorCode::bad_format,
                 {"test.gltf: /bufferViews/" + std::to_string(view) + "/byteOffset", not_a_size});
  b.doc()["bufferViews"][view]["byteOffset"] = near_2_32;
  expect_refused(load_text(b.text()), ErrorCode::bad_format,
                 {"test.gltf: /bufferViews/" + std::to_string(view) + "/byteLength", "past the end"});
  expect_refused(load_glb(glb_of(b)), ErrorCode::bad_format,
                 {"test.glb: /bufferViews/" + std::to_string(view) + "/byteLength", "past the end"});
}

TEST(HostileOffsets, GlbChunkLengthsThatRunPastTheFileAreRefused) {
  const std::vector<std::uint8_t> good = glb_of(triangle());
  ASSERT_TRUE(load_glb(good).ok());
  auto with_u32 = [&](std::size_t at, std::uint32_t v) {
    std::vector<std::uint8_t> bytes = good;
    for (int i = 0; i < 4; ++i) bytes[at + std::size_t(i)] = std::uint8_t(v >> (8 * i));
    return bytes;
  };
  const std::uint32_t json_length =
      std::uint32_t(good[12]) | std::uint32_t(good[13]) << 8 | std::uint32_t(good[14]) << 16;
  const std::size_t bin_header = 20 + json_length;
  for (std::uint32_t length : {0xFFFFFFFCu, 0xFFFFFFF8u, 0x80000000u})
    expect_refused(load_glb(with_u32(12, length)), ErrorCode::bad_format,
                   {"test.glb: GLB chunk 0", "runs past the end"});
  for (std::uint32_t length : {0xFFFFFFFCu, 40u})  // the BIN chunk holds 36 bytes
    expect_refused(load_glb(with_u32(bin_header, length)), ErrorCode::bad_format,
                   {"test.glb: GLB chunk 1", "runs past the end"});
  expect_refused(load_glb(with_u32(8, 0xFFFFFFFFu)), ErrorCode::bad_format, {"test.glb: GLB header: length"});
}

// ---- counts and strides ---------------------------------------------------------

TEST(HostileCounts, AccessorCountsOfZeroAnd2To32Minus1AreRefused) {
  for (std::uint64_t count : {std::uint64_t(0), std::uint64_t(0xFFFFFFFFu), std::uint64_t(0xFFFFFFFFFFFFFFFFu)}) {
    GltfBuilder b = triangle();
    b.doc()["accessors"][0]["count"] = count;
    const Result<LoadedScene> loaded = load_text(b.text());
    ASSERT_FALSE(loaded.ok()) << count;
    EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << loaded.error().message;
    EXPECT_TRUE(contains(loaded.error().message, "test.gltf")) << loaded.error().message;
  }
  GltfBuilder b = triangle();
  b.doc()["accessors"][0]["count"] = 0xFFFFFFFFu;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"/accessors/0/count", "4294967295 is not in 1.."});
}

TEST(HostileCounts, StridesZeroLoadsSmallerThanAnElementIsRefused) {
  GltfBuilder b = triangle();
  b.doc()["bufferViews"][0]["byteStride"] = 0;  // tightly packed, as without one
  EXPECT_TRUE(load_text(b.text()).ok());
  b.doc()["bufferViews"][0]["byteStride"] = 4;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"/accessors/0", "smaller than an element"});
  b.doc()["bufferViews"][0]["byteStride"] = 2;
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf", "byteStride"});
}

// ---- deep JSON, deep and cyclic hierarchies ---------------------------------------

// A triangle whose document carries `depth` arrays nested in its extras.
std::string nested_extras(std::size_t depth) {
  std::string text = triangle().text();
  const std::size_t close = text.rfind('}');
  return text.substr(0, close) + ",\"extras\":" + std::string(depth, '[') + std::string(depth, ']') + "}";
}

TEST(HostileDepth, JsonNested100000DeepIsRefusedNamingTheLimit) {
  expect_refused(load_text(nested_extras(100000)), ErrorCode::bad_format,
                 {"test.gltf: the JSON nests", "deeper than 128 levels"});
}

TEST(HostileDepth, JsonAtTheDepthLimitLoadsOneDeeperIsRefused) {
  // The document is level 1, so 127 arrays in its extras reach level 128.
  EXPECT_TRUE(load_text(nested_extras(127)).ok());
  expect_refused(load_text(nested_extras(128)), ErrorCode::bad_format, {"deeper than 128 levels"});
}

// `depth` nodes, each the only child of the one before.
GltfBuilder chain(std::size_t depth) {
  GltfBuilder b;
  b.doc()["scenes"] = json::array({{{"nodes", {0}}}});
  b.doc()["scene"] = 0;
  json& nodes = b.doc()["nodes"];
  for (std::size_t i = 0; i < depth; ++i) nodes.push_back(i + 1 < depth ? json{{"children", {i + 1}}} : json::object());
  return b;
}

TEST(HostileDepth, NodeChain100000DeepIsRefused) {
  expect_refused(load_text(chain(100000).text()), ErrorCode::bad_format,
                 {"test.gltf: /nodes/1024", "deeper than facet's limit of 1024"});
}

TEST(HostileDepth, NodeChainAtTheLimitLoadsAndItsWalksAreIterative) {
  Result<LoadedScene> loaded = load_text(chain(1024).text());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->scene.nodes.size(), 1024u);
  expect_refused(load_text(chain(1025).text()), ErrorCode::bad_format, {"/nodes/1024", "1025 levels deep"});
}

// Scenes built in code have no depth limit: SceneParticles walks a 100,000-deep
// chain without recursion.
TEST(HostileDepth, SceneParticlesWalksA100000DeepChain) {
  Scene scene;
  scene.nodes.resize(100000);
  for (std::uint32_t i = 0; i + 1 < scene.nodes.size(); ++i) scene.nodes[i].children = {i + 1};
  scene.scenes.push_back({});
  scene.scenes[0].nodes = {0};
  Result<SceneParticles> particles = SceneParticles::create(scene, 0);
  ASSERT_TRUE(particles.ok()) << particles.error().message;
  EXPECT_TRUE(particles->systems().empty());
}

TEST(HostileDepth, CyclesAreRefused) {
  GltfBuilder b;
  b.doc()["nodes"] = json::array({{{"children", {1}}}, {{"children", {2}}}, {{"children", {0}}}});
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /nodes/", "cycle in the node hierarchy"});
  b.doc()["nodes"] = json::array({{{"children", {0}}}});
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /nodes/0/children/0", "its own child"});
}

// ---- versions ---------------------------------------------------------------------

Result<LoadedScene> with_version(const json& version) {
  GltfBuilder b = triangle();
  b.doc()["asset"]["version"] = version;
  return load_text(b.text());
}

TEST(HostileVersion, VersionsThatDoNotFitAnIntAreRefusedNotThrown) {
  expect_refused(with_version("9999999999999.0"), ErrorCode::bad_format,
                 {"test.gltf: /asset/version", "'9999999999999.0' is not a version like 2.0"});
  expect_refused(with_version("2.99999999999999999999"), ErrorCode::bad_format, {"/asset/version"});
  expect_refused(with_version("2147483647.0"), ErrorCode::unsupported, {"/asset/version", "glTF 2147483647.0"});
  expect_refused(with_version("2147483648.0"), ErrorCode::bad_format, {"/asset/version"});
  for (const char* bad : {"", ".", "2.", ".0", "2.0.0", "-2.0", "+2.0", " 2.0", "2.0 ", "2"})
    expect_refused(with_version(bad), ErrorCode::bad_format, {"/asset/version", "is not a version like 2.0"});
  expect_refused(with_version(2.0), ErrorCode::bad_format, {"/asset/version", "not a string"});
  EXPECT_TRUE(with_version("2.0").ok());
  EXPECT_TRUE(with_version("2.1").ok());
}

TEST(HostileVersion, ALongVersionIsQuotedShort) {
  const Result<LoadedScene> loaded = with_version(std::string(100000, '9') + ".0");
  expect_refused(loaded, ErrorCode::bad_format, {"/asset/version", "..."});
  EXPECT_LT(loaded.error().message.size(), 200u);
}

TEST(HostileVersion, MinVersionThatDoesNotFitIsRefused) {
  GltfBuilder b = triangle();
  b.doc()["asset"]["minVersion"] = "99999999999.0";
  expect_refused(load_text(b.text()), ErrorCode::bad_format, {"test.gltf: /asset/minVersion"});
}

// ---- sizes a file decides, against the budget ---------------------------------------

// `count` unsigned-byte indices (all 0, from a buffer the file gives no bytes:
// gltf_document.h) drawing `mode` over a 3-vertex triangle.
std::string strip_of(std::uint64_t count, int mode, bool normals) {
  json parsed = json::parse(triangle().text());
  parsed["buffers"].push_back({{"byteLength", count}});
  parsed["bufferViews"].push_back({{"buffer", 1}, {"byteLength", count}, {"target", test::gl_element_array_buffer}});
  parsed["accessors"].push_back({{"bufferView", parsed["bufferViews"].size() - 1},
                                 {"componentType", test::gl_unsigned_byte},
                                 {"count", count},
                                 {"type", "SCALAR"}});
  json& primitive = parsed["meshes"][0]["primitives"][0];
  primitive["indices"] = parsed["accessors"].size() - 1;
  primitive["mode"] = mode;
  if (normals) {
    parsed["accessors"].push_back(parsed["accessors"][0]);
    primitive["attributes"]["NORMAL"] = parsed["accessors"].size() - 1;
  }
  return parsed.dump();
}

constexpr int strip = 5, fan = 6;

TEST(HostileBudget, A20MillionTriangleStripIsRefusedBeforeItIsExpanded) {
  expect_refused(load_text(strip_of(20000002, strip, false)), ErrorCode::budget_exceeded,
                 {"test.gltf: /meshes/0/primitives/0", "60000000 indices after expanding a triangle strip",
                  "flat-shaded", "over the memory budget of 268435456 bytes"});
  expect_refused(load_text(strip_of(20000002, strip, true)), ErrorCode::budget_exceeded,
                 {"test.gltf: /meshes/0/primitives/0", "60000000 indices", "memory budget"});
}

TEST(HostileBudget, A20MillionTriangleFanIsRefusedBeforeItIsExpanded) {
  expect_refused(load_text(strip_of(20000002, fan, false)), ErrorCode::budget_exceeded,
                 {"test.gltf: /meshes/0/primitives/0", "after expanding a triangle fan", "memory budget"});
}

TEST(HostileBudget, ASmallStripAndFanStillLoad) {
  for (int mode : {strip, fan}) {
    Result<LoadedScene> loaded = load_text(strip_of(1000, mode, false));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    test::expect_scene_invariants(*loaded);
  }
}

// `emitters` nodes, each with a FACET_particle_emitter of `capacity`.
std::string emitters(std::size_t count, std::uint32_t capacity) {
  GltfBuilder b;
  b.use_extension("FACET_particle_emitter", false);
  for (std::size_t i = 0; i < count; ++i)
    b.add_node({{"extensions", {{"FACET_particle_emitter", {{"capacity", capacity}}}}}});
  b.doc()["scenes"][0]["nodes"] = json::array();
  for (std::size_t i = 0; i < count; ++i) b.doc()["scenes"][0]["nodes"].push_back(i);
  return b.text();
}

TEST(HostileBudget, SixtyFourEmittersAtTheLargestCapacityAreRefused) {
  expect_refused(load_text(emitters(64, 65536)), ErrorCode::budget_exceeded,
                 {"test.gltf: /nodes/", "/extensions/FACET_particle_emitter", "capacity 65536 particles",
                  "over the memory budget of 268435456 bytes"});
}

TEST(HostileBudget, OneEmitterAtTheLargestCapacityLoads) {
  Result<LoadedScene> loaded = load_text(emitters(1, 65536));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_GE(loaded->peak_load_bytes, 65536u * 512u);
}

// ---- values of the wrong JSON type ---------------------------------------------------

TEST(HostileTypes, NodePropertiesOfTheWrongTypeAreRefusedWithTheirPointer) {
  auto with_node = [](const json& node) {
    GltfBuilder b = triangle();
    b.doc()["nodes"][0] = node;
    return load_text(b.text());
  };
  expect_refused(with_node({{"mesh", true}}), ErrorCode::bad_format, {"test.gltf: /nodes/0/mesh", "not an index"});
  expect_refused(with_node({{"mesh", 0}, {"translation", {"NaN", 0, 0}}}), ErrorCode::bad_format,
                 {"test.gltf: /nodes/0/translation/0", "not a number"});
  expect_refused(with_node({{"mesh", 0}, {"children", {"1"}}}), ErrorCode::bad_format,
                 {"test.gltf: /nodes/0/children/0", "not an index"});
  expect_refused(with_node({{"mesh", -1}}), ErrorCode::bad_format, {"/nodes/0/mesh"});
  EXPECT_TRUE(with_node({{"mesh", 0}, {"translation", {1, 2, 3}}}).ok());
}

// The same for every property the loader reads, not only the nodes': each value
// changed to another JSON type is refused, naming its pointer.
TEST(HostileTypes, EveryReadPropertyOfTheWrongTypeIsRefusedWithItsPointer) {
  struct Case {
    const char* pointer;
    json value;
    const char* what;
  };
  const Case cases[] = {
      {"/scene", "0", "not an index"},
      {"/accessors/0/count", "3", "not a whole number"},
      {"/accessors/0/componentType", 5126.5, "not a whole number"},
      {"/accessors/0/max", {1, "x", 1}, "not a number"},
      {"/bufferViews/0/byteOffset", -4, "not a whole number"},
      {"/buffers/0/byteLength", nullptr, "not a whole number"},
      {"/meshes/0/primitives/0/indices", true, "not an index"},
      {"/meshes/0/primitives/0/mode", "4", "not a whole number"},
      {"/meshes/0/primitives/0/attributes", json::array(), "not an object"},
      {"/materials", json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {"1", 1, 1, 1}}}}}}), "not a number"},
      {"/materials", json::array({{{"doubleSided", "yes"}}}), "not true or false"},
      {"/cameras", json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 1}, {"znear", "0.1"}}}}}),
       "not a number"},
      {"/extensions",
       {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"color", {"a", "b", "c"}}}}}}}},
       "not a number"},
      {"/meshes/0/primitives", json::array({7}), "not an object"},
      {"/nodes", json::object(), "not an array"},
  };
  for (const Case& c : cases) {
    json doc = json::parse(triangle().text());
    doc[json::json_pointer(c.pointer)] = c.value;
    const Result<LoadedScene> loaded = load_text(doc.dump());
    SCOPED_TRACE(c.pointer);
    expect_refused(loaded, ErrorCode::bad_format, {"test.gltf: " + std::string(c.pointer), c.what});
  }
  EXPECT_TRUE(load_text(triangle().text()).ok());
}

// A property the schema requires, left out: refused naming its pointer, where
// tinygltf's own message names no object.
TEST(HostileTypes, ARequiredPropertyLeftOutIsRefusedWithItsPointer) {
  for (const char* pointer :
       {"/accessors/0/count", "/accessors/0/componentType", "/accessors/0/type", "/bufferViews/0/buffer",
        "/bufferViews/0/byteLength", "/buffers/0/byteLength", "/meshes/0/primitives/0/attributes"}) {
    json doc = json::parse(triangle().text());
    const json::json_pointer p(pointer);
    doc.at(p.parent_pointer()).erase(p.back());
    const Result<LoadedScene> loaded = load_text(doc.dump());
    SCOPED_TRACE(pointer);
    expect_refused(loaded, ErrorCode::bad_format, {"test.gltf: " + std::string(pointer), "missing (required)"});
  }
}

// What tinygltf refuses by value, in its own words and naming no object
// ("Invalid `byteStride' value", "Invalid camera type"): refused first with
// the JSON pointer of the value and what it should be.
TEST(HostileMessages, ValuesTinygltfRefusesAreNamedByTheirPointer) {
  struct Case {
    const char* pointer;
    json value;
    const char* named;  // the pointer the message must hold
    const char* what;
  };
  const json perspective_only = {{"type", "orthographic"}, {"perspective", {{"yfov", 1}, {"znear", 0.1}}}};
  const json spot_light = {{"KHR_lights_punctual", {{"lights", {{{"type", "spot"}}}}}}};
  const Case cases[] = {
      {"/bufferViews/0/byteStride", 2, "/bufferViews/0/byteStride", "a multiple of 4 from 4 to 252"},
      {"/bufferViews/0/byteStride", 256, "/bufferViews/0/byteStride", "a multiple of 4 from 4 to 252"},
      {"/accessors/0/componentType", 5124, "/accessors/0/componentType", "is not a component type"},
      {"/materials", json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1}}}}}}),
       "/materials/0/pbrMetallicRoughness/baseColorFactor", "4 numbers"},
      {"/materials", json::array({{{"emissiveFactor", {1, 1}}}}), "/materials/0/emissiveFactor", "3 numbers"},
      {"/cameras", json::array({{{"type", "fisheye"}}}), "/cameras/0/type", "perspective or orthographic"},
      {"/cameras", json::array({{{"type", "perspective"}}}), "/cameras/0/perspective", "missing (required)"},
      {"/cameras", json::array({perspective_only}), "/cameras/0/orthographic", "missing (required)"},
      {"/extensions", spot_light, "/extensions/KHR_lights_punctual/lights/0/spot", "missing (required)"},
      {"/accessors/0/sparse",
       {{"count", 1}, {"values", {{"bufferView", 0}}}},
       "/accessors/0/sparse/indices",
       "missing (required)"},
      {"/accessors/0/sparse",
       {{"count", 1}, {"indices", {{"bufferView", 0}, {"componentType", 5123}}}},
       "/accessors/0/sparse/values",
       "missing (required)"},
      {"/meshes/0/primitives/0/attributes/COLOR_0", "x", "/meshes/0/primitives/0/attributes/COLOR_0", "not an index"},
      {"/meshes/0/primitives/0/targets", json::array({{{"POSITION", -1}}}), "/meshes/0/primitives/0/targets/0/POSITION",
       "not an index"},
      {"/animations", json::array({-1}), "/animations/0", "not an object"},
      {"/materials", json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", json::object()}}}}}),
       "/materials/0/pbrMetallicRoughness/baseColorTexture/index", "missing (required)"},
      {"/accessors/0/bufferView", 7, "/accessors/0/bufferView", "7 is not a buffer view (the file has 1)"},
  };
  for (const Case& c : cases) {
    json doc = json::parse(triangle().text());
    doc[json::json_pointer(c.pointer)] = c.value;
    SCOPED_TRACE(c.named);
    expect_refused(load_text(doc.dump()), ErrorCode::bad_format, {"test.gltf: " + std::string(c.named), c.what});
  }
  // The neighbours that load: the smallest and largest strides.
  for (int stride : {12, 252}) {
    const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::size_t floats = std::size_t(stride) / 4;
    std::vector<float> strided(floats * 2 + 3, 0.0f);
    for (std::size_t v = 0; v < 3; ++v)
      for (std::size_t c = 0; c < 3; ++c) strided[v * floats + c] = xyz[v * 3 + c];
    GltfBuilder b;
    const int view = b.add_view(strided, test::gl_array_buffer, stride);
    const int position = b.add_accessor(GltfBuilder::over(view, xyz, test::gl_float, "VEC3", false));
    b.add_node({{"mesh", b.add_mesh({{"attributes", {{"POSITION", position}}}})}});
    const Result<LoadedScene> loaded = load_text(b.text());
    EXPECT_TRUE(loaded.ok()) << stride << ": " << loaded.error().message;
  }
}

// A buffer's bytes that tinygltf would refuse as "Failed to decode 'uri'"
// (quoting the whole data URI) or "Invalid `byteLength'": refused naming the
// buffer, how many bytes it holds and how many its byteLength says.
TEST(HostileMessages, BufferBytesThatDoNotMatchTheirLengthAreNamedByPointer) {
  json doc = json::parse(triangle().text());
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA";  // 3 bytes, not 36
  expect_refused(load_text(doc.dump()), ErrorCode::bad_format, {"test.gltf: /buffers/0/uri", "3 bytes", "36"});
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,";
  expect_refused(load_text(doc.dump()), ErrorCode::bad_format, {"test.gltf: /buffers/0/uri", "0 bytes"});
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AA*A";
  expect_refused(load_text(doc.dump()), ErrorCode::bad_format, {"test.gltf: /buffers/0/uri", "not base64"});

  // The BIN chunk holds 36 bytes; the buffer says 40.
  expect_refused(load_glb(glb_of(triangle(), 40)), ErrorCode::bad_format,
                 {"test.glb: /buffers/0/byteLength", "40", "36"});
  EXPECT_TRUE(load_glb(glb_of(triangle(), 36)).ok());
}

// A far plane of 1e300 is a finite double but infinity as the float facet keeps:
// the message says that, where the camera would otherwise give "no view".
TEST(HostileMessages, AFarPlaneBeyondAFloatIsCalledThat) {
  json doc = json::parse(triangle().text());
  doc["cameras"] =
      json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 1}, {"znear", 0.1}, {"zfar", 1e300}}}}});
  const Result<LoadedScene> loaded = load_text(doc.dump());
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "test.gltf: /cameras/0/perspective/zfar")) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "finite number (a float")) << loaded.error().message;
}

// tinygltf's own words name an image "image[0]": facet's message names its JSON
// pointer instead, whether the load fails or warns.
TEST(HostileMessages, TinygltfMessagesNameTheImageByItsPointer) {
  json doc = json::parse(triangle().text());
  doc["images"] = json::array({{{"uri", "data:image/png;base64,@@@@"}}});
  doc["textures"] = json::array({{{"source", 0}}});
  const Result<LoadedScene> loaded = load_text(doc.dump());
  std::string said = loaded.ok() ? joined(loaded->warnings) : loaded.error().message;
  EXPECT_TRUE(contains(said, "/images/0")) << said;
  EXPECT_FALSE(contains(said, "image[0]")) << said;
}

// The triangle with a base colour texture from image `uri`, loaded from a file
// named `name` in a directory of its own: a glTF read from memory has no
// directory, and every external file is refused for that first.
Result<LoadedScene> load_with_image(const std::string& uri, const std::string& name) {
  json doc = json::parse(triangle().text());
  doc["images"] = json::array({{{"uri", uri}}});
  doc["textures"] = json::array({{{"source", 0}}});
  doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("facet_hostile_" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (name + ".gltf")) << doc.dump();
  return load_gltf((dir / (name + ".gltf")).string());
}

// An image whose URI is empty: one warning that says so, not "File not found"
// nor "an absolute path", and a placeholder in its place.
TEST(HostileMessages, AnEmptyImageUriIsCalledThatOnce) {
  const Result<LoadedScene> loaded = load_with_image("", "empty_uri");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  int empty_uri = 0;
  for (const std::string& w : loaded->warnings) {
    EXPECT_FALSE(contains(w, "File not found")) << w;
    EXPECT_FALSE(contains(w, "absolute path")) << w;
    empty_uri += contains(w, "refused: an empty URI") ? 1 : 0;
  }
  EXPECT_EQ(empty_uri, 1);
}

// An image file that is not there: the file's refusal and the placeholder,
// each said once, not tinygltf's "Failed to load external 'uri'" beside them.
TEST(HostileMessages, AMissingImageFileIsCalledThatOnce) {
  const Result<LoadedScene> loaded = load_with_image("missing.png", "missing_image");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  int refused = 0, placeholder = 0;
  for (const std::string& w : loaded->warnings) {
    EXPECT_FALSE(contains(w, "Failed to load external")) << w;
    refused += contains(w, "missing.png' refused: No such file") ? 1 : 0;
    placeholder += contains(w, "/images/0: could not be read; a placeholder") ? 1 : 0;
  }
  EXPECT_EQ(refused, 1) << joined(loaded->warnings);
  EXPECT_EQ(placeholder, 1) << joined(loaded->warnings);
}

}  // namespace
}  // namespace facet
