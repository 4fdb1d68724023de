// The glTF loader on files the tests write themselves (gltf_builder.h), each
// aimed at one promise of gltf_loader.h: untrusted URIs stay in the glTF's
// directory, the memory budget refuses before reading or decoding, the GLB
// container is checked, versions and extensions are refused or warned of,
// accessors convert as the spec says, broken hierarchies and indices are
// refused with their JSON pointer, flat normals, KHR_texture_transform, images
// (placeholders, downscaling, RGB565), KHR_lights_punctual and cameras.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <future>

#include "backends/display/png/png_io.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/image.h"
#include "tests/gltf/corpus_files.h"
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

// The counter-clockwise triangle (0,0,0) (1,0,0) (0,1,0), facing +Z, as one mesh
// on one node; `extra` attributes are added to its primitive.
GltfBuilder triangle(const json& extra_attributes = json::object()) {
  GltfBuilder b;
  json primitive = {{"attributes", {{"POSITION", b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0})}}}};
  for (const auto& [name, accessor] : extra_attributes.items()) primitive["attributes"][name] = accessor;
  b.add_node({{"mesh", b.add_mesh(primitive)}});
  return b;
}

const MeshData& first_primitive(const LoadedScene& loaded) { return loaded.scene.meshes.at(0).primitives.at(0).data; }

// PNG bytes of a width x height image, texel (x, y) = colour(x, y), through
// facet's PNG writer.
std::vector<std::uint8_t> png_bytes(std::int32_t width, std::int32_t height,
                                    const std::function<Rgba8(int, int)>& colour) {
  Result<Image> image = Image::create(width, height, PixelFormat::abgr8888);
  EXPECT_TRUE(image.ok());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image->set_pixel(x, y, colour(x, y));
  test::TempDir dir;
  const Status written = write_png(dir / "image.png", image->surface());
  EXPECT_TRUE(written.ok()) << written.message();
  return test::read_file(dir / "image.png");
}

// A PNG whose header says width x height and that has no image data: enough for a
// loader that sizes images from their headers, undecodable for one that does not.
std::vector<std::uint8_t> png_header_only(std::uint32_t width, std::uint32_t height) {
  auto crc32 = [](const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
      c ^= p[i];
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
  };
  auto put32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(v >> shift));
  };
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> ihdr = {'I', 'H', 'D', 'R'};
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // 8-bit RGBA, deflate, no filter, no interlace
  put32(out, 13);
  out.insert(out.end(), ihdr.begin(), ihdr.end());
  put32(out, crc32(ihdr.data(), ihdr.size()));
  const std::uint8_t iend[] = {'I', 'E', 'N', 'D'};
  put32(out, 0);
  out.insert(out.end(), iend, iend + 4);
  put32(out, crc32(iend, 4));
  return out;
}

// The triangle with texcoords (0,0) (1,0) (0,1) and a material whose base colour
// texture is `image` (a glTF image object); `texture_info` is merged into the
// material's baseColorTexture (an extension, a texCoord).
GltfBuilder textured_triangle(const json& image, const json& texture_info = json::object()) {
  GltfBuilder b;
  const int positions = b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int normals =
      b.add_values(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, test::gl_float, "VEC3", false, test::gl_array_buffer);
  const int uvs =
      b.add_values(std::vector<float>{0, 0, 1, 0, 0, 1}, test::gl_float, "VEC2", false, test::gl_array_buffer);
  b.doc()["images"].push_back(image);
  b.doc()["textures"].push_back({{"source", 0}});
  json base = {{"index", 0}};
  base.update(texture_info);
  b.doc()["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorTexture", base}}}});
  b.add_node({{"mesh", b.add_mesh({{"attributes", {{"POSITION", positions}, {"NORMAL", normals}, {"TEXCOORD_0", uvs}}},
                                   {"material", 0}})}});
  return b;
}

// An image object for `png` held in a buffer view of `b`.
json embedded_image(GltfBuilder& b, const std::vector<std::uint8_t>& png) {
  return {{"bufferView", b.add_view(png)}, {"mimeType", "image/png"}};
}

long max_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// ---- files are untrusted ------------------------------------------------------

// dir/model/ holds the glTF; dir/x.bin is a real buffer file outside it, which
// every hostile URI below tries to reach.
class UntrustedFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(model);
    std::filesystem::create_directories(model + "/sub");
    const GltfBuilder b = triangle();
    test::write_file(dir / "x.bin", b.buffer().data(), b.buffer().size());
  }
  // Writes model/a.gltf naming `uri` as its buffer and loads it.
  Result<LoadedScene> load_with_buffer_uri(const std::string& uri) {
    const GltfBuilder b = triangle();
    const std::string text = b.text_external(uri);
    test::write_file(model + "/a.gltf", text);
    b.dump("a.gltf", text, Validity::invalid);
    return load_gltf(model + "/a.gltf");
  }
  void expect_refused(const std::string& uri, ErrorCode code) {
    SCOPED_TRACE(uri);
    Result<LoadedScene> loaded = load_with_buffer_uri(uri);
    ASSERT_FALSE(loaded.ok()) << "the buffer " << uri << " was read";
    EXPECT_EQ(loaded.code(), code) << loaded.error().message;
    EXPECT_TRUE(contains(loaded.error().message, uri)) << loaded.error().message;
    EXPECT_TRUE(contains(loaded.error().message, "a.gltf")) << loaded.error().message;
  }
  test::TempDir dir;
  const std::string model = dir / "model";
};

TEST_F(UntrustedFiles, ABufferBesideTheFileLoads) {
  const std::string path = triangle().write_external(model, "a.gltf", "a.bin", Validity::valid);
  Result<LoadedScene> loaded = load_gltf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(first_primitive(*loaded).vertex_count(), 3u);
  test::expect_scene_invariants(*loaded);
}

TEST_F(UntrustedFiles, ABufferInASubdirectoryLoads) {
  const GltfBuilder b = triangle();
  test::write_file(model + "/sub/a.bin", b.buffer().data(), b.buffer().size());
  Result<LoadedScene> loaded = load_with_buffer_uri("sub/a.bin");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
}

TEST_F(UntrustedFiles, DotDotLeavingTheDirectoryIsRefused) {
  expect_refused("../x.bin", ErrorCode::file_unreadable);
  expect_refused("sub/../../x.bin", ErrorCode::file_unreadable);
}

TEST_F(UntrustedFiles, AnAbsolutePathIsRefused) { expect_refused("/etc/passwd", ErrorCode::file_unreadable); }

TEST_F(UntrustedFiles, ASymbolicLinkLeadingOutIsRefused) {
  ASSERT_EQ(::symlink((dir / "x.bin").c_str(), (model + "/link.bin").c_str()), 0);
  expect_refused("link.bin", ErrorCode::file_unreadable);
}

TEST_F(UntrustedFiles, ASymbolicLinkStayingInsideLoads) {
  const GltfBuilder b = triangle();
  test::write_file(model + "/sub/real.bin", b.buffer().data(), b.buffer().size());
  ASSERT_EQ(::symlink("sub/real.bin", (model + "/inside.bin").c_str()), 0);
  Result<LoadedScene> loaded = load_with_buffer_uri("inside.bin");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
}

// A FIFO would block a reader until a writer comes: the load must return at once.
// Should it block, the test opens the FIFO's other end so that it ends, and fails.
void expect_prompt_refusal(const std::string& fifo, const std::function<Result<LoadedScene>()>& load,
                           const std::string& named) {
  std::future<Result<LoadedScene>> pending = std::async(std::launch::async, load);
  if (pending.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    ADD_FAILURE() << "the load is blocked on the FIFO";
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd >= 0) ::close(fd);
  }
  Result<LoadedScene> loaded = pending.get();
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::file_unreadable) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, named)) << loaded.error().message;
}

TEST_F(UntrustedFiles, AFifoBufferIsRefusedPromptly) {
  const std::string fifo = model + "/pipe.bin";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_prompt_refusal(
      fifo, [&] { return load_with_buffer_uri("pipe.bin"); }, "pipe.bin");
}

TEST_F(UntrustedFiles, AFifoGltfIsRefusedPromptly) {
  const std::string fifo = model + "/pipe.gltf";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_prompt_refusal(
      fifo, [&] { return load_gltf(fifo); }, "pipe.gltf");
}

TEST_F(UntrustedFiles, ADirectoryIsRefused) {
  std::filesystem::create_directories(model + "/folder.bin");
  expect_refused("folder.bin", ErrorCode::file_unreadable);
  Result<LoadedScene> loaded = load_gltf(model);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::file_unreadable) << loaded.error().message;
}

TEST_F(UntrustedFiles, AMissingBufferIsNotFoundAndNamed) { expect_refused("missing.bin", ErrorCode::file_not_found); }

TEST_F(UntrustedFiles, AMissingGltfIsNotFound) {
  Result<LoadedScene> loaded = load_gltf(model + "/none.gltf");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::file_not_found);
  EXPECT_TRUE(contains(loaded.error().message, "none.gltf")) << loaded.error().message;
}

TEST_F(UntrustedFiles, FromMemoryWithoutADirectoryExternalUrisAreRefused) {
  const GltfBuilder b = triangle();
  test::write_file(model + "/a.bin", b.buffer().data(), b.buffer().size());
  const std::string text = b.text_external("a.bin");
  b.dump("a.gltf", text, Validity::invalid);
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
  Result<LoadedScene> refused = load_gltf_from_memory(bytes, text.size(), "memory.gltf", "");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.code(), ErrorCode::file_unreadable) << refused.error().message;
  EXPECT_TRUE(contains(refused.error().message, "memory.gltf")) << refused.error().message;
  // The same bytes with the directory given load.
  Result<LoadedScene> loaded = load_gltf_from_memory(bytes, text.size(), "memory.gltf", model);
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
}

// A directory named with a trailing slash, as callers often do, is the same directory.
TEST_F(UntrustedFiles, ABaseDirWithATrailingSlashReadsBuffersInIt) {
  const GltfBuilder b = triangle();
  test::write_file(model + "/a.bin", b.buffer().data(), b.buffer().size());
  const std::string text = b.text_external("a.bin");
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
  Result<LoadedScene> loaded = load_gltf_from_memory(bytes, text.size(), "memory.gltf", model + "/");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  test::write_file(model + "/a.gltf", text);
  Result<LoadedScene> from_file = load_gltf(dir.path() + "//model//a.gltf");
  EXPECT_TRUE(from_file.ok()) << from_file.error().message;
}

// ---- memory budget -------------------------------------------------------------

// A 1 GiB buffer file (sparse: no disk used) against a 1 MiB budget: refused from
// its size, before a byte is read; reading it would have raised the peak
// resident memory by a gibibyte.
TEST(GltfBudget, ABufferOverTheBudgetIsRefusedBeforeItIsRead) {
  test::TempDir dir;
  GltfBuilder b = triangle();
  const std::uint64_t big = 1ull << 30;
  const std::string path = b.write_external(dir.path(), "big.gltf", "big.bin", Validity::valid);
  ASSERT_EQ(::truncate((dir / "big.bin").c_str(), off_t(big)), 0);
  json doc = json::parse(b.text_external("big.bin"));
  doc["buffers"][0]["byteLength"] = big;
  test::write_file(path, doc.dump());
  GltfLoadOptions options;
  options.memory_budget_bytes = 1u << 20;
  const long rss_before = max_rss_kib();
  Result<LoadedScene> loaded = load_gltf(path, options);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::budget_exceeded) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "big.bin")) << loaded.error().message;
  EXPECT_LT(max_rss_kib() - rss_before, 256 * 1024) << "the buffer was read";
}

TEST(GltfBudget, TheTextItselfCountsAgainstTheBudget) {
  const std::string text = triangle().text();
  GltfLoadOptions options;
  options.memory_budget_bytes = text.size();  // the text, but not what parsing it costs
  Result<LoadedScene> loaded = load_text(text, options);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::budget_exceeded) << loaded.error().message;
}

// The budget a load needed is exactly enough; a byte less is refused.
TEST(GltfBudget, ThePeakIsEnoughAndOneByteLessIsNot) {
  GltfBuilder b = triangle();
  const std::string text = b.text();
  b.dump("triangle.gltf", text, Validity::valid);
  Result<LoadedScene> unlimited = load_text(text);
  ASSERT_TRUE(unlimited.ok()) << unlimited.error().message;
  const std::uint64_t peak = unlimited->peak_load_bytes;
  ASSERT_GT(peak, text.size());
  GltfLoadOptions options;
  options.memory_budget_bytes = peak;
  EXPECT_TRUE(load_text(text, options).ok());
  options.memory_budget_bytes = peak - 1;
  Result<LoadedScene> refused = load_text(text, options);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.code(), ErrorCode::budget_exceeded) << refused.error().message;
}

// 16000 x 16000 RGBA is 1 GB decoded, over the default 256 MiB: refused from the
// header, which is all the image has (decoding it would fail differently).
TEST(GltfBudget, AnImageHeaderOverTheBudgetIsRefusedWithoutDecoding) {
  GltfBuilder b = textured_triangle(json::object());
  b.doc()["images"][0] = embedded_image(b, png_header_only(16000, 16000));
  const std::string text = b.text();
  b.dump("huge_image.gltf", text, Validity::invalid);
  const long rss_before = max_rss_kib();
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::budget_exceeded) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "/images/0")) << loaded.error().message;
  EXPECT_LT(max_rss_kib() - rss_before, 256 * 1024);
}

// Past 16384 texels on a side no budget is asked: the image is given up.
TEST(GltfBudget, AnImageOverTheSideLimitBecomesAPlaceholder) {
  GltfBuilder b = textured_triangle(json::object());
  b.doc()["images"][0] = embedded_image(b, png_header_only(20000, 20000));
  const std::string text = b.text();
  b.dump("wide_image.gltf", text, Validity::invalid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->scene.images.size(), 1u);
  EXPECT_TRUE(loaded->scene.images[0].placeholder);
  EXPECT_TRUE(any_contains(loaded->warnings, "/images/0")) << joined(loaded->warnings);
  EXPECT_TRUE(any_contains(loaded->warnings, "20000x20000")) << joined(loaded->warnings);
}

// ---- GLB container ---------------------------------------------------------------

class GlbContainer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::corpus_available()) GTEST_SKIP() << "glTF corpus not found at " << test::corpus_dir();
    box = test::read_file(test::corpus_dir() + "/sample-assets/Box/glTF-Binary/Box.glb");
    ASSERT_GT(box.size(), 28u);
  }
  static void put32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + std::size_t(i)] = std::uint8_t(v >> (8 * i));
  }
  static std::uint32_t get32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | bytes[at + std::size_t(i)];
    return v;
  }
  void expect_refused(const std::vector<std::uint8_t>& bytes, const std::string& why) {
    SCOPED_TRACE(why);
    Result<LoadedScene> loaded = load_gltf_from_memory(bytes.data(), bytes.size(), "box.glb", "");
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << loaded.error().message;
    EXPECT_TRUE(contains(loaded.error().message, "GLB")) << loaded.error().message;
    EXPECT_TRUE(contains(loaded.error().message, why)) << loaded.error().message;
  }
  std::vector<std::uint8_t> box;
};

TEST_F(GlbContainer, IntactBoxLoadsFromMemory) {
  Result<LoadedScene> loaded = load_gltf_from_memory(box.data(), box.size(), "box.glb", "");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(first_primitive(*loaded).vertex_count(), 24u);
  test::expect_scene_invariants(*loaded);
}

TEST_F(GlbContainer, WrongVersion) {
  std::vector<std::uint8_t> bytes = box;
  put32(bytes, 4, 1);
  expect_refused(bytes, "version 1");
}

TEST_F(GlbContainer, LengthFieldDiffersFromTheSize) {
  std::vector<std::uint8_t> bytes = box;
  put32(bytes, 8, std::uint32_t(box.size() + 4));
  expect_refused(bytes, "length");
  bytes = box;
  bytes.insert(bytes.end(), 4, 0x20);  // four bytes more than the header says
  expect_refused(bytes, "length");
}

TEST_F(GlbContainer, ChunkLengthPastTheEnd) {
  std::vector<std::uint8_t> bytes = box;
  put32(bytes, 12, std::uint32_t(box.size()));  // the JSON chunk, rounded to 4 by the file's own size
  ASSERT_EQ(box.size() % 4, 0u);
  expect_refused(bytes, "past the end");
}

TEST_F(GlbContainer, ChunkLengthNotAMultipleOfFour) {
  std::vector<std::uint8_t> bytes = box;
  put32(bytes, 12, get32(box, 12) - 1);
  expect_refused(bytes, "multiple of 4");
}

TEST_F(GlbContainer, FirstChunkNotJson) {
  std::vector<std::uint8_t> bytes = box;
  put32(bytes, 16, 0x004E4942);  // "BIN\0"
  expect_refused(bytes, "JSON");
}

TEST_F(GlbContainer, TruncatedToElevenBytes) {
  const std::vector<std::uint8_t> bytes(box.begin(), box.begin() + 11);
  expect_refused(bytes, "header");
}

// ---- versions and extensions -------------------------------------------------------

TEST(GltfVersions, AnUnknownRequiredExtensionIsUnsupportedAndNamed) {
  GltfBuilder b = triangle();
  b.use_extension("EXT_facet_unknown", true);
  const std::string text = b.text();
  b.dump("required.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::unsupported);
  EXPECT_TRUE(contains(loaded.error().message, "EXT_facet_unknown")) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "/extensionsRequired/0")) << loaded.error().message;
}

TEST(GltfVersions, AnUnknownUsedExtensionLoadsWithAWarning) {
  GltfBuilder b = triangle();
  b.use_extension("EXT_facet_unknown", false);
  const std::string text = b.text();
  b.dump("used.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_TRUE(any_contains(loaded->warnings, "EXT_facet_unknown")) << joined(loaded->warnings);
}

TEST(GltfVersions, SupportedRequiredExtensionsLoad) {
  for (const std::string& name : supported_gltf_extensions()) {
    GltfBuilder b = triangle();
    b.use_extension(name, true);
    Result<LoadedScene> loaded = load_text(b.text());
    EXPECT_TRUE(loaded.ok()) << name << ": " << loaded.error().message;
  }
}

TEST(GltfVersions, Version1IsUnsupported) {
  GltfBuilder b = triangle();
  b.doc()["asset"]["version"] = "1.0";
  const std::string text = b.text();
  b.dump("v1.gltf", text, Validity::invalid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::unsupported) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "/asset/version")) << loaded.error().message;
}

TEST(GltfVersions, MinVersion21IsUnsupported) {
  GltfBuilder b = triangle();
  b.doc()["asset"]["version"] = "2.1";
  b.doc()["asset"]["minVersion"] = "2.1";
  const std::string text = b.text();
  b.dump("min21.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::unsupported) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "/asset/minVersion")) << loaded.error().message;
}

TEST(GltfVersions, Version21WithMinVersion20Loads) {
  GltfBuilder b = triangle();
  b.doc()["asset"]["version"] = "2.1";
  b.doc()["asset"]["minVersion"] = "2.0";
  EXPECT_TRUE(load_text(b.text()).ok());
}

// ---- accessors ---------------------------------------------------------------------

// Values of one component type, as stored and as the spec converts them
// (glTF 2.0 3.11 "Animations" table and KHR_mesh_quantization: signed
// f = max(c / (2^(n-1) - 1), -1), unsigned f = c / (2^n - 1)).
struct ComponentCase {
  const char* name;
  int component_type;
  bool normalized;
  std::vector<double> stored;  // 6 values
  std::vector<float> expected;
};

template <class T>
std::vector<T> as(const std::vector<double>& v) {
  return std::vector<T>(v.begin(), v.end());
}

// An accessor of `c`'s values in `b`, with `type` (VEC2 or VEC3).
int add_component_accessor(GltfBuilder& b, const ComponentCase& c, const std::string& type) {
  switch (c.component_type) {
    case test::gl_byte: return b.add_attribute(as<std::int8_t>(c.stored), c.component_type, type, c.normalized);
    case test::gl_unsigned_byte:
      return b.add_attribute(as<std::uint8_t>(c.stored), c.component_type, type, c.normalized);
    case test::gl_short: return b.add_attribute(as<std::int16_t>(c.stored), c.component_type, type, c.normalized);
    case test::gl_unsigned_short:
      return b.add_attribute(as<std::uint16_t>(c.stored), c.component_type, type, c.normalized);
    default: return b.add_attribute(as<float>(c.stored), c.component_type, type, c.normalized);
  }
}

std::vector<ComponentCase> component_cases() {
  const std::vector<double> bytes = {-128, -127, -1, 0, 64, 127}, ubytes = {0, 1, 51, 128, 254, 255},
                            shorts = {-32768, -32767, -1, 0, 16384, 32767},
                            ushorts = {0, 1, 13107, 32768, 65534, 65535};
  auto scaled = [](const std::vector<double>& v, double max, bool is_signed) {
    std::vector<float> out;
    for (double c : v) out.push_back(float(is_signed ? std::max(c / max, -1.0) : c / max));
    return out;
  };
  auto same = [](const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); };
  return {
      {"byte_normalized", test::gl_byte, true, bytes, scaled(bytes, 127, true)},
      {"byte", test::gl_byte, false, bytes, same(bytes)},
      {"ubyte_normalized", test::gl_unsigned_byte, true, ubytes, scaled(ubytes, 255, false)},
      {"ubyte", test::gl_unsigned_byte, false, ubytes, same(ubytes)},
      {"short_normalized", test::gl_short, true, shorts, scaled(shorts, 32767, true)},
      {"short", test::gl_short, false, shorts, same(shorts)},
      {"ushort_normalized", test::gl_unsigned_short, true, ushorts, scaled(ushorts, 65535, false)},
      {"ushort", test::gl_unsigned_short, false, ushorts, same(ushorts)},
      {"float", test::gl_float, false, {-1.5, 0, 0.25, 3e10, -7, 1}, {-1.5f, 0, 0.25f, 3e10f, -7, 1}},
  };
}

class ComponentTypes : public ::testing::TestWithParam<ComponentCase> {};

// As POINTS, so that the vertices stay as they are (no flat normals).
TEST_P(ComponentTypes, PositionsConvertAsTheSpecSays) {
  const ComponentCase& c = GetParam();
  GltfBuilder b;
  b.use_extension("KHR_mesh_quantization", true);
  b.add_node(
      {{"mesh", b.add_mesh({{"attributes", {{"POSITION", add_component_accessor(b, c, "VEC3")}}}, {"mode", 0}})}});
  const std::string text = b.text();
  b.dump("positions.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = first_primitive(*loaded);
  EXPECT_EQ(d.topology, PrimitiveTopology::points);
  ASSERT_EQ(d.positions.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(d.positions[i], c.expected[i]) << "component " << i;
  test::expect_scene_invariants(*loaded);
}

TEST_P(ComponentTypes, TexcoordsConvertAsTheSpecSays) {
  const ComponentCase& c = GetParam();
  GltfBuilder b;
  b.use_extension("KHR_mesh_quantization", true);
  const int positions = b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int uvs = add_component_accessor(b, c, "VEC2");
  b.add_node({{"mesh", b.add_mesh({{"attributes", {{"POSITION", positions}, {"TEXCOORD_0", uvs}}}, {"mode", 0}})}});
  const std::string text = b.text();
  b.dump("texcoords.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = first_primitive(*loaded);
  ASSERT_EQ(d.texcoords.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(d.texcoords[i], c.expected[i]) << "component " << i;
}

INSTANTIATE_TEST_SUITE_P(Gltf, ComponentTypes, ::testing::ValuesIn(component_cases()),
                         [](const ::testing::TestParamInfo<ComponentCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(GltfAccessors, NormalizedExtremesAreExact) {
  const std::vector<ComponentCase> cases = component_cases();
  EXPECT_EQ(cases[0].expected[0], -1.0f);       // BYTE -128
  EXPECT_EQ(cases[0].expected[1], -1.0f);       // BYTE -127
  EXPECT_EQ(cases[0].expected[5], 1.0f);        // BYTE 127
  EXPECT_EQ(cases[2].expected[5], 1.0f);        // UBYTE 255
  EXPECT_EQ(cases[4].expected[0], -1.0f);       // SHORT -32768
  EXPECT_EQ(cases[4].expected[5], 1.0f);        // SHORT 32767
  EXPECT_EQ(cases[6].expected[5], 1.0f);        // USHORT 65535
  EXPECT_FLOAT_EQ(cases[2].expected[2], 0.2f);  // UBYTE 51
  EXPECT_FLOAT_EQ(cases[6].expected[2], 0.2f);  // USHORT 13107
}

// Colours: unsigned byte and short normalized, float; VEC3 gains alpha 1.
TEST(GltfAccessors, ColorsConvertAndGainAlpha) {
  GltfBuilder b;
  const int positions = b.add_positions({0, 0, 0, 1, 0, 0});
  const int c8 = b.add_attribute(std::vector<std::uint8_t>{255, 0, 51, 128, 0, 255, 255, 255}, test::gl_unsigned_byte,
                                 "VEC4", true);
  const int c16 = b.add_attribute(std::vector<std::uint16_t>{65535, 0, 13107, 0, 65535, 65535}, test::gl_unsigned_short,
                                  "VEC3", true);
  const int cf = b.add_attribute(std::vector<float>{0.5f, 0.25f, 1, 0.75f, 0, 1, 0, 0}, test::gl_float, "VEC4");
  for (int color : {c8, c16, cf})
    b.add_mesh({{"attributes", {{"POSITION", positions}, {"COLOR_0", color}}}, {"mode", 0}});
  for (int m = 0; m < 3; ++m) b.add_node({{"mesh", m}});
  b.doc()["scenes"][0]["nodes"] = {0, 1, 2};
  const std::string text = b.text();
  b.dump("colors.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const std::vector<float> expected[3] = {
      {1, 0, 0.2f, 128 / 255.0f, 0, 1, 1, 1}, {1, 0, 0.2f, 1, 0, 1, 1, 1}, {0.5f, 0.25f, 1, 0.75f, 0, 1, 0, 0}};
  for (int m = 0; m < 3; ++m) {
    const std::vector<float>& colors = loaded->scene.meshes.at(std::size_t(m)).primitives.at(0).data.colors;
    ASSERT_EQ(colors.size(), 8u) << "mesh " << m;
    for (std::size_t i = 0; i < 8; ++i)
      EXPECT_FLOAT_EQ(colors[i], expected[m][i]) << "mesh " << m << " component " << i;
  }
}

// Normals as signed normalized bytes and shorts (KHR_mesh_quantization).
TEST(GltfAccessors, QuantizedNormals) {
  GltfBuilder b;
  b.use_extension("KHR_mesh_quantization", true);
  const int positions = b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int n8 =
      b.add_attribute(std::vector<std::int8_t>{0, 0, 127, 0, -127, 0, -128, 0, 0}, test::gl_byte, "VEC3", true);
  const int n16 =
      b.add_attribute(std::vector<std::int16_t>{0, 0, 32767, 0, -32768, 0, 32767, 0, 0}, test::gl_short, "VEC3", true);
  for (int normals : {n8, n16}) b.add_mesh({{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}}});
  b.add_node({{"mesh", 0}});
  b.add_node({{"mesh", 1}});
  b.doc()["scenes"][0]["nodes"] = {0, 1};
  const std::string text = b.text();
  b.dump("normals.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const std::vector<float> expected8 = {0, 0, 1, 0, -1, 0, -1, 0, 0}, expected16 = {0, 0, 1, 0, -1, 0, 1, 0, 0};
  EXPECT_EQ(loaded->scene.meshes.at(0).primitives.at(0).data.normals, expected8);
  EXPECT_EQ(loaded->scene.meshes.at(1).primitives.at(0).data.normals, expected16);
}

// One buffer view, byteStride 20: position (3 floats at 0), texcoord (2 unsigned
// shorts normalized at 12), colour (4 unsigned bytes normalized at 16).
TEST(GltfAccessors, InterleavedViewWithStride) {
  GltfBuilder b;
  std::vector<std::uint8_t> bytes(3 * 20, 0);
  const float positions[3][3] = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}};
  const std::uint16_t uvs[3][2] = {{0, 0}, {65535, 0}, {0, 32768}};
  const std::uint8_t colors[3][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 51}};
  for (int v = 0; v < 3; ++v) {
    std::memcpy(&bytes[std::size_t(v) * 20], positions[v], 12);
    std::memcpy(&bytes[std::size_t(v) * 20 + 12], uvs[v], 4);
    std::memcpy(&bytes[std::size_t(v) * 20 + 16], colors[v], 4);
  }
  const int view = b.add_view(bytes.data(), bytes.size(), test::gl_array_buffer, 20);
  GltfBuilder::Accessor p{view, 0, test::gl_float, 3, "VEC3", false, {0, 0, 0}, {2, 3, 0}, nullptr};
  GltfBuilder::Accessor t{view, 12, test::gl_unsigned_short, 3, "VEC2", true, nullptr, nullptr, nullptr};
  GltfBuilder::Accessor c{view, 16, test::gl_unsigned_byte, 3, "VEC4", true, nullptr, nullptr, nullptr};
  const json attributes = {
      {"POSITION", b.add_accessor(p)}, {"TEXCOORD_0", b.add_accessor(t)}, {"COLOR_0", b.add_accessor(c)}};
  b.add_node({{"mesh", b.add_mesh({{"attributes", attributes}, {"mode", 0}})}});
  const std::string text = b.text();
  b.dump("interleaved.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = first_primitive(*loaded);
  EXPECT_EQ(d.positions, (std::vector<float>{0, 0, 0, 2, 0, 0, 0, 3, 0}));
  EXPECT_EQ(d.texcoords, (std::vector<float>{0, 0, 1, 0, 0, float(32768 / 65535.0)}));
  EXPECT_EQ(d.colors, (std::vector<float>{1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 0.2f}));
}

// A quad as two triangles with normals (so no flat expansion), indices of each
// unsigned type: the same list, stored in 16 bits.
TEST(GltfAccessors, IndexTypesGiveTheSameList) {
  for (int type : {test::gl_unsigned_byte, test::gl_unsigned_short, test::gl_unsigned_int}) {
    SCOPED_TRACE(type);
    GltfBuilder b;
    const int positions = b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    const int normals = b.add_attribute(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, test::gl_float, "VEC3");
    const int indices = b.add_indices({0, 1, 2, 2, 1, 3}, type);
    b.add_node(
        {{"mesh", b.add_mesh({{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}}, {"indices", indices}})}});
    const std::string text = b.text();
    b.dump("indices" + std::to_string(type) + ".gltf", text, Validity::valid);
    Result<LoadedScene> loaded = load_text(text);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const MeshData& d = first_primitive(*loaded);
    EXPECT_EQ(d.indices16, (std::vector<std::uint16_t>{0, 1, 2, 2, 1, 3}));
    EXPECT_TRUE(d.indices32.empty());
    EXPECT_EQ(d.vertex_count(), 4u);
  }
}

// Past 65535 the indices stay 32-bit.
TEST(GltfAccessors, LargeIndicesStay32Bit) {
  test::TempDir dir;
  GltfBuilder b;
  const std::uint32_t count = 65537;
  std::vector<float> positions, normals;
  for (std::uint32_t i = 0; i < count; ++i) {
    positions.insert(positions.end(), {float(i % 256), float(i / 256), 0});
    normals.insert(normals.end(), {0, 0, 1});
  }
  const int p = b.add_positions(positions);
  const int n = b.add_attribute(normals, test::gl_float, "VEC3");
  const int indices = b.add_indices({0, 1, 65536, 65536, 1, 2}, test::gl_unsigned_int);
  b.add_node({{"mesh", b.add_mesh({{"attributes", {{"POSITION", p}, {"NORMAL", n}}}, {"indices", indices}})}});
  Result<LoadedScene> loaded = load_gltf(b.write_external(dir.path(), "large.gltf", "large.bin", Validity::valid));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = first_primitive(*loaded);
  EXPECT_TRUE(d.indices16.empty());
  EXPECT_EQ(d.indices32, (std::vector<std::uint32_t>{0, 1, 65536, 65536, 1, 2}));
  EXPECT_EQ(d.vertex_count(), count);
}

// Four float positions; the sparse part replaces vertices 1 and 3.
json sparse_part(GltfBuilder& b) {
  const int indices = b.add_view(std::vector<std::uint8_t>{1, 3});
  const int values = b.add_view(std::vector<float>{9, 8, 7, -1, -2, -3});
  return {{"count", 2},
          {"indices", {{"bufferView", indices}, {"componentType", test::gl_unsigned_byte}}},
          {"values", {{"bufferView", values}}}};
}

TEST(GltfAccessors, SparseWithABaseView) {
  GltfBuilder b;
  const int base = b.add_view(std::vector<float>{0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3}, test::gl_array_buffer);
  GltfBuilder::Accessor a{base, 0, test::gl_float, 4, "VEC3", false, {-1, -2, -3}, {9, 8, 7}, sparse_part(b)};
  b.add_node({{"mesh", b.add_mesh({{"attributes", {{"POSITION", b.add_accessor(a)}}}, {"mode", 0}})}});
  const std::string text = b.text();
  b.dump("sparse.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(first_primitive(*loaded).positions, (std::vector<float>{0, 0, 0, 9, 8, 7, 2, 2, 2, -1, -2, -3}));
}

TEST(GltfAccessors, SparseWithoutABaseViewStartsFromZeros) {
  GltfBuilder b;
  GltfBuilder::Accessor a{-1, 0, test::gl_float, 4, "VEC3", false, {-1, -2, -3}, {9, 8, 7}, sparse_part(b)};
  b.add_node({{"mesh", b.add_mesh({{"attributes", {{"POSITION", b.add_accessor(a)}}}, {"mode", 0}})}});
  const std::string text = b.text();
  b.dump("sparse_zeros.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(first_primitive(*loaded).positions, (std::vector<float>{0, 0, 0, 9, 8, 7, 0, 0, 0, -1, -2, -3}));
}

// ---- hierarchy and indices -------------------------------------------------------------

Result<LoadedScene> load_invalid(GltfBuilder& b, const std::string& name) {
  const std::string text = b.text();
  b.dump(name, text, Validity::invalid);
  return load_text(text);
}

// Nodes 1 and 2 are each other's child; node 0 is the scene's root.
TEST(GltfHierarchy, ACycleIsRefusedNamingANode) {
  GltfBuilder b = triangle();
  b.add_node({{"children", {2}}});
  b.add_node({{"children", {1}}});
  Result<LoadedScene> loaded = load_invalid(b, "cycle.gltf");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "/nodes/")) << loaded.error().message;
}

TEST(GltfHierarchy, ANodeWithTwoParentsIsRefusedNamingIt) {
  GltfBuilder b = triangle();
  b.add_node({{"children", {3}}});
  b.add_node({{"children", {3}}});
  b.add_node(json::object());
  b.doc()["scenes"][0]["nodes"] = {0, 1, 2};
  Result<LoadedScene> loaded = load_invalid(b, "two_parents.gltf");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "/nodes/2/children/0")) << loaded.error().message;
}

TEST(GltfHierarchy, AnIndexPastTheVertexCountIsRefused) {
  GltfBuilder b;
  const int positions = b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  b.add_node({{"mesh", b.add_mesh({{"attributes", {{"POSITION", positions}}},
                                   {"indices", b.add_indices({0, 1, 3}, test::gl_unsigned_short)}})}});
  Result<LoadedScene> loaded = load_invalid(b, "index_oob.gltf");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << loaded.error().message;
  EXPECT_TRUE(contains(loaded.error().message, "/meshes/0/primitives/0/indices")) << loaded.error().message;
}

// ---- normals -----------------------------------------------------------------------

// Five vertices, three triangles sharing them: (0 1 2) counter-clockwise seen
// from +Z, (1 2 3) clockwise (so facing -Z), (0 1 4) slanted: face normal
// (0, -1, 1) / sqrt 2. Vertex k's red is k / 4, which tells them apart.
GltfBuilder shared_vertex_mesh(bool unlit) {
  GltfBuilder b;
  const int positions = b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 1, 1});
  const int colors =
      b.add_attribute(std::vector<float>{0, 0, 0, 1, 0.25f, 0, 0, 1, 0.5f, 0, 0, 1, 0.75f, 0, 0, 1, 1, 0, 0, 1},
                      test::gl_float, "VEC4");
  json primitive = {{"attributes", {{"POSITION", positions}, {"COLOR_0", colors}}},
                    {"indices", b.add_indices({0, 1, 2, 1, 2, 3, 0, 1, 4}, test::gl_unsigned_short)}};
  if (unlit) {
    b.use_extension("KHR_materials_unlit", false);
    b.doc()["materials"].push_back({{"extensions", {{"KHR_materials_unlit", json::object()}}}});
    primitive["material"] = 0;
  }
  b.add_node({{"mesh", b.add_mesh(primitive)}});
  return b;
}

TEST(GltfNormals, MissingNormalsBecomeFlatFaceNormals) {
  GltfBuilder b = shared_vertex_mesh(false);
  const std::string text = b.text();
  b.dump("flat.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = first_primitive(*loaded);
  ASSERT_EQ(d.vertex_count(), 9u);
  EXPECT_EQ(d.element_count(), 9u);
  const std::uint32_t list[9] = {0, 1, 2, 1, 2, 3, 0, 1, 4};
  const float r = float(1 / std::sqrt(2.0));
  const glm::vec3 faces[3] = {{0, 0, 1}, {0, 0, -1}, {0, -r, r}};
  ASSERT_EQ(d.normals.size(), 27u);
  for (std::uint32_t k = 0; k < 9; ++k) {
    SCOPED_TRACE("vertex " + std::to_string(k));
    EXPECT_EQ(d.colors[4 * k], 0.25f * float(list[k]));  // each corner is the vertex its index named
    const glm::vec3 n(d.normals[3 * k], d.normals[3 * k + 1], d.normals[3 * k + 2]);
    EXPECT_NEAR(n.x, faces[k / 3].x, 1e-6f);
    EXPECT_NEAR(n.y, faces[k / 3].y, 1e-6f);
    EXPECT_NEAR(n.z, faces[k / 3].z, 1e-6f);
    EXPECT_NEAR(std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z), 1.0f, 1e-6f);
  }
}

TEST(GltfNormals, AnUnlitMaterialKeepsNoNormals) {
  GltfBuilder b = shared_vertex_mesh(true);
  const std::string text = b.text();
  b.dump("unlit.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const MeshData& d = first_primitive(*loaded);
  EXPECT_TRUE(d.normals.empty());
  EXPECT_EQ(d.vertex_count(), 5u);
  EXPECT_EQ(d.indices16, (std::vector<std::uint16_t>{0, 1, 2, 1, 2, 3, 0, 1, 4}));
  EXPECT_TRUE(loaded->scene.materials.at(0).unlit);
}

// ---- metallic-roughness ------------------------------------------------------------

std::size_t count_containing(const std::vector<std::string>& lines, const std::string& part) {
  return std::size_t(
      std::count_if(lines.begin(), lines.end(), [&](const std::string& l) { return contains(l, part); }));
}

TEST(GltfMaterials, MetallicRoughnessFactorsLoadAndUnsampledMapsAreWarnedOfOnce) {
  GltfBuilder b = textured_triangle(json::object());
  b.doc()["images"][0] = embedded_image(b, png_bytes(2, 2, [](int, int) { return Rgba8{255, 255, 255, 255}; }));
  json& m = b.doc()["materials"][0];
  m["name"] = "brass";
  m["pbrMetallicRoughness"]["metallicFactor"] = 0.25;
  m["pbrMetallicRoughness"]["roughnessFactor"] = 0.5;
  m["normalTexture"] = {{"index", 0}};
  m["occlusionTexture"] = {{"index", 0}};
  const std::string text = b.text();
  b.dump("metallic_roughness.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const SceneMaterial& brass = loaded->scene.materials.at(0);
  EXPECT_EQ(brass.metallic, 0.25f);
  EXPECT_EQ(brass.roughness, 0.5f);
  const std::vector<std::string>& w = loaded->warnings;
  EXPECT_EQ(count_containing(w, "'brass': normalTexture is not sampled"), 1u) << joined(w);
  EXPECT_EQ(count_containing(w, "'brass': occlusionTexture is not sampled"), 1u) << joined(w);
  EXPECT_EQ(count_containing(w, "/materials/0/normalTexture"), 1u) << joined(w);
  EXPECT_EQ(count_containing(w, "emissiveTexture"), 0u) << joined(w);
  EXPECT_EQ(count_containing(w, "metallicRoughnessTexture"), 0u) << joined(w);
}

TEST(GltfMaterials, FactorsDefaultToOneAndAreClampedIntoRange) {
  GltfBuilder b = textured_triangle(json::object());
  b.doc()["images"][0] = embedded_image(b, png_bytes(2, 2, [](int, int) { return Rgba8{255, 255, 255, 255}; }));
  const std::string plain = b.text();
  Result<LoadedScene> loaded = load_text(plain);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->scene.materials.at(0).metallic, 1.0f);
  EXPECT_EQ(loaded->scene.materials.at(0).roughness, 1.0f);
  EXPECT_EQ(count_containing(loaded->warnings, "not sampled"), 0u) << joined(loaded->warnings);
  b.doc()["materials"][0]["pbrMetallicRoughness"]["roughnessFactor"] = 1.5;
  b.doc()["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0}};
  loaded = load_text(b.text());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->scene.materials.at(0).roughness, 1.0f);
  EXPECT_EQ(count_containing(loaded->warnings, "roughnessFactor: outside [0, 1], clamped"), 1u)
      << joined(loaded->warnings);
  EXPECT_EQ(count_containing(loaded->warnings, "metallicRoughnessTexture is not sampled"), 1u)
      << joined(loaded->warnings);
}

// ---- KHR_texture_transform ----------------------------------------------------------

std::vector<float> transformed_uvs(const json& transform) {
  GltfBuilder b = textured_triangle(json::object(), {{"extensions", {{"KHR_texture_transform", transform}}}});
  b.doc()["images"][0] = embedded_image(b, png_bytes(2, 2, [](int x, int y) {
                                          return Rgba8{std::uint8_t(x * 255), std::uint8_t(y * 255), 0, 255};
                                        }));
  b.use_extension("KHR_texture_transform", false);
  const std::string text = b.text();
  b.dump("transform.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? first_primitive(*loaded).texcoords : std::vector<float>{};
}

void expect_uvs(const std::vector<float>& got, const std::vector<float>& expected) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-6f) << "component " << i;
}

// The triangle's texcoords are (0,0) (1,0) (0,1).
TEST(GltfTextureTransform, OffsetOnly) {
  expect_uvs(transformed_uvs({{"offset", {0.5, 0.25}}}), {0.5f, 0.25f, 1.5f, 0.25f, 0.5f, 1.25f});
}

TEST(GltfTextureTransform, ScaleOnly) { expect_uvs(transformed_uvs({{"scale", {2, 3}}}), {0, 0, 2, 0, 0, 3}); }

// u' = cos r u + sin r v, v' = -sin r u + cos r v: a quarter turn takes (1,0) to
// (0,-1) and (0,1) to (1,0) (the rotation of glTF issue 1563 and the sample
// model TextureTransformTest; see the next test).
TEST(GltfTextureTransform, RotationOnly) {
  expect_uvs(transformed_uvs({{"rotation", 1.5707963267948966}}), {0, 0, 0, -1, 1, 0});
}

// The extension's example: "only the lower left quadrant of the source image,
// rotated clockwise 90 degrees". Offset last, scale first: T * R * S.
TEST(GltfTextureTransform, TheSpecExampleSelectsTheLowerLeftQuadrant) {
  expect_uvs(transformed_uvs({{"offset", {0, 1}}, {"rotation", 1.57079632679}, {"scale", {0.5, 0.5}}}),
             {0, 1, 0, 0.5f, 0.5f, 1});
}

// ---- images ---------------------------------------------------------------------------

TEST(GltfImages, GarbageBytesBecomeAPlaceholderWithAWarning) {
  GltfBuilder b = textured_triangle(json::object());
  b.doc()["images"][0] = embedded_image(b, std::vector<std::uint8_t>(64, 0xA5));
  Result<LoadedScene> loaded = load_invalid(b, "garbage_image.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->scene.images.size(), 1u);
  EXPECT_TRUE(loaded->scene.images[0].placeholder);
  EXPECT_TRUE(any_contains(loaded->warnings, "/images/0")) << joined(loaded->warnings);
  test::expect_scene_invariants(*loaded);
}

TEST(GltfImages, AMissingImageFileBecomesAPlaceholderWithAWarning) {
  test::TempDir dir;
  GltfBuilder b = textured_triangle({{"uri", "nothere.png"}});
  Result<LoadedScene> loaded = load_gltf(b.write(dir.path(), "missing_image.gltf", Validity::invalid));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->scene.images.size(), 1u);
  EXPECT_TRUE(loaded->scene.images[0].placeholder);
  EXPECT_TRUE(any_contains(loaded->warnings, "/images/0")) << joined(loaded->warnings);
}

TEST(GltfImages, AnImageFileBesideTheGltfLoads) {
  test::TempDir dir;
  GltfBuilder b = textured_triangle({{"uri", "tex.png"}});
  b.add_side_file("tex.png", png_bytes(4, 2, [](int x, int y) {
                    return Rgba8{std::uint8_t(x * 60), std::uint8_t(y * 200), 7, 255};
                  }));
  Result<LoadedScene> loaded = load_gltf(b.write(dir.path(), "image_file.gltf", Validity::valid));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const SceneImage& image = loaded->scene.images.at(0);
  EXPECT_FALSE(image.placeholder);
  EXPECT_EQ(image.width, 4u);
  EXPECT_EQ(image.height, 2u);
  EXPECT_EQ(image.pixels.at((1 * 4 + 3) * 4 + 0), 180);  // texel (3, 1), red
  EXPECT_EQ(image.pixels.at((1 * 4 + 3) * 4 + 1), 200);
}

Result<LoadedScene> load_image(const std::vector<std::uint8_t>& png, const TexturePolicy& policy,
                               const std::string& name) {
  GltfBuilder b = textured_triangle(json::object());
  b.doc()["images"][0] = embedded_image(b, png);
  const std::string text = b.text();
  b.dump(name, text, Validity::valid);
  GltfLoadOptions options;
  options.textures = policy;
  return load_text(text, options);
}

// 256 x 256 of uniform 4 x 4 blocks, block (bx, by) = (4 bx, 4 by, 2 (bx + by)):
// halved twice to 64 x 64, each texel is its block's colour exactly.
TEST(GltfImages, MaxSize64HalvesA256ImageTwice) {
  auto block = [](int x, int y) {
    const int bx = x / 4, by = y / 4;
    return Rgba8{std::uint8_t(4 * bx), std::uint8_t(4 * by), std::uint8_t(2 * (bx + by)), 255};
  };
  Result<LoadedScene> loaded = load_image(png_bytes(256, 256, block), {64, TextureFormat::rgba8}, "max64.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const SceneImage& image = loaded->scene.images.at(0);
  EXPECT_EQ(image.width, 64u);
  EXPECT_EQ(image.height, 64u);
  EXPECT_EQ(image.source_width, 256u);
  EXPECT_EQ(image.source_height, 256u);
  ASSERT_EQ(image.pixels.size(), 64u * 64u * 4u);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const Rgba8 want = block(4 * x, 4 * y);
      const std::uint8_t* p = &image.pixels[std::size_t(y * 64 + x) * 4];
      ASSERT_EQ((Rgba8{p[0], p[1], p[2], p[3]}), want) << x << "," << y;
    }
  EXPECT_EQ(loaded->memory.texture_bytes, 64u * 64u * 4u);
}

// One halving: the rounded mean of each 2 x 2 block, (sum + 2) / 4.
TEST(GltfImages, HalvingRoundsTheMean) {
  auto colour = [](int x, int y) {
    if (x < 2 && y < 2) return Rgba8{std::uint8_t(x + y == 0 ? 0 : 255), std::uint8_t(y), 10, 255};
    return Rgba8{0, 0, 0, 255};
  };
  Result<LoadedScene> loaded = load_image(png_bytes(256, 256, colour), {128, TextureFormat::rgba8}, "max128.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const SceneImage& image = loaded->scene.images.at(0);
  ASSERT_EQ(image.width, 128u);
  EXPECT_EQ(image.pixels[0], 191);  // (0 + 255 + 255 + 255) / 4 = 191.25 -> 191
  EXPECT_EQ(image.pixels[1], 1);    // (0 + 0 + 1 + 1 + 2) / 4: 0.5 rounds up
  EXPECT_EQ(image.pixels[2], 10);
  EXPECT_EQ(image.pixels[4], 0);
}

// The textured triangle with a second, 64x64 image as the material's normal
// map and a third no texture names: facet samples neither.
GltfBuilder triangle_with_unsampled_maps() {
  GltfBuilder b = textured_triangle(json::object());
  auto grey = [](int, int) { return Rgba8{128, 128, 255, 255}; };
  b.doc()["images"][0] = embedded_image(b, png_bytes(4, 2, grey));
  b.doc()["images"].push_back(embedded_image(b, png_bytes(64, 64, grey)));
  b.doc()["images"].push_back(embedded_image(b, png_bytes(32, 16, grey)));
  b.doc()["textures"].push_back({{"source", 1}});
  b.doc()["materials"][0]["normalTexture"] = {{"index", 1}};
  return b;
}

TEST(GltfImages, ImagesNoMaterialSamplesAreSizedButNotDecoded) {
  GltfBuilder b = triangle_with_unsampled_maps();
  const std::string text = b.text();
  b.dump("unsampled_maps.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  test::expect_scene_invariants(*loaded);
  const std::vector<SceneImage>& images = loaded->scene.images;
  ASSERT_EQ(images.size(), 3u);
  EXPECT_FALSE(images[0].unsampled);
  EXPECT_EQ(images[0].pixels.size(), 4u * 2u * 4u);
  for (std::size_t i : {1u, 2u}) {
    EXPECT_TRUE(images[i].unsampled) << i;
    EXPECT_TRUE(images[i].pixels.empty()) << i;
    EXPECT_EQ(images[i].width, 0u) << i;
    EXPECT_FALSE(images[i].placeholder) << i;
  }
  EXPECT_EQ(images[1].source_width, 64u) << "sized from its header";
  EXPECT_EQ(images[2].source_height, 16u);
  EXPECT_EQ(loaded->memory.texture_bytes, 4u * 2u * 4u);
  EXPECT_TRUE(any_contains(loaded->warnings, "normalTexture is not sampled")) << joined(loaded->warnings);
}

// decode_unsampled_images: every image decoded, as for a program that reads the
// other maps itself; the estimated peak counts their decoding.
TEST(GltfImages, DecodeUnsampledImagesDecodesEveryImage) {
  const std::string text = triangle_with_unsampled_maps().text();
  GltfLoadOptions options;
  options.decode_unsampled_images = true;
  Result<LoadedScene> all = load_text(text, options);
  ASSERT_TRUE(all.ok()) << all.error().message;
  test::expect_scene_invariants(*all);
  for (const SceneImage& image : all->scene.images) EXPECT_FALSE(image.unsampled);
  EXPECT_EQ(all->memory.texture_bytes, (4u * 2u + 64u * 64u + 32u * 16u) * 4u);
  Result<LoadedScene> sampled = load_text(text);
  ASSERT_TRUE(sampled.ok()) << sampled.error().message;
  EXPECT_LT(sampled->peak_load_bytes + 64u * 64u * 4u, all->peak_load_bytes);
}

// The peak is of what is held at once: the decoder's scratch of one image is
// given back before the next, so two equal images peak below twice one's
// scratch, and a budget of the reported peak is enough.
TEST(GltfImages, TheDecodersScratchIsGivenBackImageByImage) {
  auto colour = [](int x, int y) { return Rgba8{std::uint8_t(x), std::uint8_t(y), 0, 255}; };
  GltfBuilder one = textured_triangle(json::object());
  one.doc()["images"][0] = embedded_image(one, png_bytes(256, 256, colour));
  GltfBuilder two = textured_triangle(json::object());
  two.doc()["images"][0] = embedded_image(two, png_bytes(256, 256, colour));
  two.doc()["images"].push_back(embedded_image(two, png_bytes(256, 256, colour)));
  two.doc()["textures"].push_back({{"source", 1}});
  two.doc()["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}});
  Result<LoadedScene> a = load_text(one.text());
  Result<LoadedScene> b = load_text(two.text());
  ASSERT_TRUE(a.ok() && b.ok());
  const std::uint64_t image = 256u * 256u * 4u;
  // The second image adds its file bytes, its kept texels and nothing of its scratch.
  EXPECT_LT(b->peak_load_bytes, a->peak_load_bytes + 2 * image);
  EXPECT_GT(b->peak_load_bytes, a->peak_load_bytes + image);
  GltfLoadOptions options;
  options.memory_budget_bytes = b->peak_load_bytes;
  EXPECT_TRUE(load_text(two.text(), options).ok());
}

// RGB565: 2 bytes a texel, each channel rounded to the nearest level,
// (v * 31 + 127) / 255 and (v * 63 + 127) / 255 (gltf_images.cpp).
TEST(GltfImages, Rgb565StorageRoundsToTheNearestLevel) {
  const Rgba8 texels[4] = {{255, 128, 8, 255}, {4, 5, 132, 255}, {0, 255, 255, 0}, {5, 2, 3, 255}};
  Result<LoadedScene> loaded = load_image(png_bytes(2, 2, [&](int x, int y) { return texels[y * 2 + x]; }),
                                          {2048, TextureFormat::rgb565}, "rgb565.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const SceneImage& image = loaded->scene.images.at(0);
  EXPECT_EQ(image.format, TextureFormat::rgb565);
  ASSERT_EQ(image.pixels.size(), 2u * 2u * 2u);
  auto texel = [&](int i) {
    std::uint16_t v;
    std::memcpy(&v, &image.pixels[std::size_t(i) * 2], 2);
    return v;
  };
  // 255 -> 31, 128 -> 32, 8 -> 1: 31 << 11 | 32 << 5 | 1.
  EXPECT_EQ(texel(0), 0xFC01);
  // 4 -> 0 (0.49 of a level), 5 -> 1 (1.24), 132 -> 16 (16.04).
  EXPECT_EQ(texel(1), (0 << 11) | (1 << 5) | 16);
  EXPECT_EQ(texel(2), (0 << 11) | (63 << 5) | 31);
  // 5 -> 1 (0.61), 2 -> 0 (0.49), 3 -> 0 (0.36).
  EXPECT_EQ(texel(3), (1 << 11) | (0 << 5) | 0);
  EXPECT_EQ(loaded->memory.texture_bytes, 8u);
}

// ---- KHR_lights_punctual and cameras ---------------------------------------------------

TEST(GltfLights, PunctualLightsHaveTheFilesValues) {
  GltfBuilder b = triangle();
  b.use_extension("KHR_lights_punctual", false);
  b.doc()["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "directional"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 3.0}, {"name", "sun"}},
      {{"type", "point"}, {"color", {0.0, 1.0, 0.0}}, {"intensity", 20.0}, {"range", 7.5}},
      {{"type", "spot"}, {"intensity", 100.0}, {"spot", {{"innerConeAngle", 0.25}, {"outerConeAngle", 0.5}}}},
  };
  b.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
  b.doc()["scenes"][0]["nodes"] = {0, 1};
  const std::string text = b.text();
  b.dump("lights.gltf", text, Validity::valid);
  Result<LoadedScene> loaded = load_text(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const std::vector<SceneLight>& lights = loaded->scene.lights;
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_EQ(lights[0].type, PunctualLightType::directional);
  EXPECT_EQ(lights[0].name, "sun");
  EXPECT_EQ(lights[0].color, glm::vec3(1.0f, 0.5f, 0.25f));
  EXPECT_EQ(lights[0].intensity, 3.0f);
  EXPECT_EQ(lights[1].type, PunctualLightType::point);
  EXPECT_EQ(lights[1].color, glm::vec3(0, 1, 0));
  EXPECT_EQ(lights[1].intensity, 20.0f);
  EXPECT_EQ(lights[1].range, 7.5f);
  EXPECT_EQ(lights[2].type, PunctualLightType::spot);
  EXPECT_EQ(lights[2].color, glm::vec3(1, 1, 1));  // the default
  EXPECT_EQ(lights[2].range, 0.0f);                // absent: infinite
  EXPECT_EQ(lights[2].inner_cone_angle, 0.25f);
  EXPECT_EQ(lights[2].outer_cone_angle, 0.5f);
  EXPECT_EQ(loaded->scene.nodes.at(1).light, 2u);
  EXPECT_EQ(loaded->scene.nodes.at(0).light, scene_no_index);
}

// ---- emissive -----------------------------------------------------------------------

TEST(GltfMaterials, EmissiveFactorIsReadAndItsStrengthExtensionWarned) {
  GltfBuilder b = triangle();
  b.doc()["materials"] = {{{"emissiveFactor", {0.25, 0.5, 1.0}}},
                          {{"emissiveFactor", {1.0, 1.0, 1.0}},
                           {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}}};
  b.use_extension("KHR_materials_emissive_strength", false);
  Result<LoadedScene> loaded = load_text(b.text());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->scene.materials.at(0).emissive, glm::vec3(0.25f, 0.5f, 1.0f));
  EXPECT_EQ(loaded->scene.materials.at(1).emissive, glm::vec3(1.0f));
  EXPECT_TRUE(any_contains(loaded->warnings, "/materials/1")) << joined(loaded->warnings);
  EXPECT_TRUE(any_contains(loaded->warnings, "KHR_materials_emissive_strength")) << joined(loaded->warnings);
}

TEST(GltfMaterials, AnEmissiveFactorOfTwoNumbersIsRefused) {
  GltfBuilder b = triangle();
  b.doc()["materials"] = {{{"emissiveFactor", {0.25, 0.5}}}};
  Result<LoadedScene> loaded = load_invalid(b, "emissive.gltf");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::bad_format);
  // tinygltf refuses this one itself, in its words (no JSON pointer).
  EXPECT_TRUE(contains(loaded.error().message, "emissiveFactor")) << loaded.error().message;
}

TEST(GltfCameras, YfovBeyondPiIsClampedWithAWarning) {
  GltfBuilder b = triangle();
  b.doc()["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 3.5}, {"znear", 0.1}}}}};
  Result<LoadedScene> loaded = load_invalid(b, "wide_camera.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const SceneCamera& camera = loaded->scene.cameras.at(0);
  EXPECT_GT(camera.yfov, 0.0f);
  EXPECT_LT(camera.yfov, 3.14159265f);
  EXPECT_TRUE(any_contains(loaded->warnings, "/cameras/0/perspective/yfov")) << joined(loaded->warnings);
}

TEST(GltfCameras, ZfarNotBeyondZnearIsRefused) {
  const json cameras[] = {
      {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 1.0}, {"zfar", 0.5}}}},
      {{"type", "orthographic"}, {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 2.0}, {"zfar", 2.0}}}},
  };
  for (const json& camera : cameras) {
    SCOPED_TRACE(camera.dump());
    GltfBuilder b = triangle();
    b.doc()["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}}}}, camera};
    Result<LoadedScene> loaded = load_invalid(b, "zfar.gltf");
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << loaded.error().message;
    EXPECT_TRUE(contains(loaded.error().message, "/cameras/1")) << loaded.error().message;
  }
}

}  // namespace
}  // namespace facet
