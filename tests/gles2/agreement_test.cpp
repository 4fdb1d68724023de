// Agreement with the software backend (issue 7): every golden picture of the
// software backend (tests/apps/golden_scenes_test.cpp, tests/apps/gltf_golden_test.cpp;
// the particle scenes in XRGB8888) is drawn again through Gles2Backend and compared with the float build's
// reference PNG. GL's fill rules, interpolation and texture filtering differ from
// the rasterizer's at edges and in the last bits, so the bar is not identical
// bytes but the picture's: at most 1 % of pixels with a channel off by more than
// 24 levels, and a PSNR of at least 35 dB. Each case prints one line
//   agreement <name>: off>24 X.XX % max M psnr P dB
// (also as the test's "agreement" property). Where a case fails, or with
// FACET_KEEP_AGREEMENT_IMAGES=1, the GL picture and a diff picture are written
// under <test binary>_images in the directory ctest runs it in (the test's build
// directory) to look at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>

#include "apps/common/demo_scene.h"
#include "apps/common/gltf_view.h"
#include "backends/display/png/png_io.h"
#include "bench/mesa_reference/image_diff.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/image.h"
#include "tests/gles2/gles2_fixture.h"
#include "tests/golden/golden_cases.h"
#include "tests/support/test_paths.h"

namespace facet::gles2::test {
namespace {

constexpr int threshold = 24;            // levels of 255 a channel may be off by
constexpr double max_off_percent = 1.0;  // pixels off by more than threshold
constexpr double min_psnr_db = 35.0;

// GL renders in float whatever facet::real is, so the float build's pictures
// are the ones to agree with.
std::string reference_path(const std::string& name) {
  return facet::test::source_dir() + "/tests/golden/reference/" + name + ".png";
}

// Black where equal, grey (4 x the largest channel difference) within the
// threshold, magenta beyond it.
Image diff_picture(const Image& a, const Image& b) {
  Image diff = *Image::create(a.width, a.height, PixelFormat::abgr8888);
  for (std::int32_t y = 0; y < a.height; ++y)
    for (std::int32_t x = 0; x < a.width; ++x) {
      const Rgba8 p = a.pixel(x, y), q = b.pixel(x, y);
      const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
      const auto grey = std::uint8_t(std::min(255, 4 * d));
      diff.set_pixel(x, y, d > threshold ? Rgba8{0xFF, 0, 0xFF, 0xFF} : Rgba8{grey, grey, grey, 0xFF});
    }
  return diff;
}

// <output dir>/<default|strict>/<name>.gles2.png and .diff.png, in the build directory.
void keep_images(const std::string& name, const Image& actual, const Image& reference) {
  namespace fs = std::filesystem;
  const fs::path base =
      fs::current_path() / "facet_gles2_agreement_test_images" / (strict_run() ? "strict" : "default") / name;
  std::error_code ignored;
  fs::create_directories(base.parent_path(), ignored);
  Image copy = actual;
  Image diff = diff_picture(actual, reference);
  const Status a = write_png(base.string() + ".gles2.png", copy.surface());
  const Status d = write_png(base.string() + ".diff.png", diff.surface());
  if (!a || !d) {
    ADD_FAILURE() << "could not keep the pictures: " << (a ? d.message() : a.message());
    return;
  }
  std::printf("agreement %s: wrote %s.gles2.png and .diff.png\n", name.c_str(), base.string().c_str());
}

// Which GL drew it ("EGL surfaceless llvmpipe (LLVM 15.0.6, 256 bits)"): the
// same test runs on EGL and on OSMesa.
void record_gl(const Gles2Backend& backend) {
  ::testing::Test::RecordProperty("gl", backend.info().context + " " + backend.info().renderer);
}

// Compares what GL drew with the reference, prints and records the numbers and
// holds them to the bar.
void expect_agreement(const std::string& name, const Image& actual) {
  const Result<Image> reference = read_png(reference_path(name));
  ASSERT_TRUE(reference.ok()) << reference.error().message;
  const Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(actual, *reference, threshold);
  ASSERT_TRUE(diff.ok()) << name << ": " << diff.error().message;
  char line[256];
  std::snprintf(line, sizeof line, "agreement %s%s: off>%d %.2f %% max %d psnr %.2f dB", strict_run() ? "strict." : "",
                name.c_str(), threshold, diff->off_percent(), diff->max_diff, diff->psnr_db);
  std::printf("%s\n", line);
  ::testing::Test::RecordProperty("agreement", line);
  const bool within = diff->off_percent() <= max_off_percent && diff->psnr_db >= min_psnr_db;
  if (!within || env_is_one("FACET_KEEP_AGREEMENT_IMAGES")) keep_images(name, actual, *reference);
  EXPECT_LE(diff->off_percent(), max_off_percent) << line;
  EXPECT_GE(diff->psnr_db, min_psnr_db) << line;
}

// ---- the demo scenes, as tests/apps/golden_scenes_test.cpp draws them ----------

using facet::test::scene_cases;
using facet::test::SceneCase;

struct Variant {
  const char* name;
  PixelFormat format;
  bool dither;
  const char* reference_suffix;
};

void PrintTo(const Variant& v, std::ostream* out) { *out << v.name; }

// The two variants that have references of their own: every other format of
// the golden test re-encodes the XRGB8888 one.
constexpr Variant variants[] = {
    {"xrgb8888", PixelFormat::xrgb8888, false, ""},
    {"rgb565_dither", PixelFormat::rgb565, true, "_rgb565_dither"},
};

std::string scene_reference(const SceneCase& c, const Variant& v) {
  return std::string("scenes/float/") + c.scene + "_" + std::to_string(c.width) + "x" + std::to_string(c.height) +
         v.reference_suffix;
}

class SceneAgreement : public ::testing::TestWithParam<std::tuple<SceneCase, Variant>> {};

TEST_P(SceneAgreement, AgreesWithTheSoftwareBackend) {
  const auto& [scene_case, variant] = GetParam();
  const apps::DemoScene* scene = apps::find_demo_scene(scene_case.scene);
  ASSERT_NE(scene, nullptr);
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  record_gl(*backend);
  Result<std::unique_ptr<apps::DemoInstance>> instance = scene->load(*backend);
  ASSERT_TRUE(instance.ok()) << instance.error().message;
  Image image = *Image::create(scene_case.width, scene_case.height, variant.format);
  RenderTarget target;
  target.color = image.surface();
  target.dither = variant.dither;
  const Status rendered = (*instance)->render(target, scene_case.frame);
  ASSERT_TRUE(rendered.ok()) << rendered.message();
  expect_agreement(scene_reference(scene_case, variant), image);
}

std::string scene_case_name(const ::testing::TestParamInfo<SceneAgreement::ParamType>& info) {
  const auto& [scene_case, variant] = info.param;
  return std::string(scene_case.scene) + "_" + variant.name;
}

INSTANTIATE_TEST_SUITE_P(Gles2, SceneAgreement,
                         ::testing::Combine(::testing::ValuesIn(scene_cases), ::testing::ValuesIn(variants)),
                         scene_case_name);

// The particle scenes (facet::test::particle_scene_cases): their dynamic
// meshes written by update_mesh, blended over the opaque draws, against the
// float build's XRGB8888 references, held to the same bar. Only XRGB8888:
// the software backend blends a 565 target in its stored 565 bits, which GL's
// 8-bit framebuffer does not.
constexpr Variant particle_variants[] = {{"xrgb8888", PixelFormat::xrgb8888, false, ""}};

INSTANTIATE_TEST_SUITE_P(Gles2Particles, SceneAgreement,
                         ::testing::Combine(::testing::ValuesIn(facet::test::particle_scene_cases),
                                            ::testing::ValuesIn(particle_variants)),
                         scene_case_name);

// ---- the corpus models, as tests/apps/gltf_golden_test.cpp draws them ----------
#ifdef FACET_HAVE_GLTF_CORPUS

using facet::test::model_cases;
using facet::test::ModelCase;

class ModelAgreement : public ::testing::TestWithParam<ModelCase> {};

TEST_P(ModelAgreement, AgreesWithTheSoftwareBackend) {
  const ModelCase& c = GetParam();
  Result<LoadedScene> loaded = load_gltf(facet::test::gltf_corpus_dir() + "/" + c.path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  record_gl(*backend);
  apps::GltfView view(*backend);
  apps::GltfViewOptions options;
  options.camera = c.camera;
  options.scene = c.scene;
  options.background = {0x40, 0x40, 0x40, 0xFF};
  const Status prepared = view.prepare(loaded->scene, options, float(c.width) / float(c.height));
  ASSERT_TRUE(prepared.ok()) << prepared.message();
  Image image = *Image::create(c.width, c.height, PixelFormat::xrgb8888);
  RenderTarget target;
  target.color = image.surface();
  const Status rendered = view.render(target);
  ASSERT_TRUE(rendered.ok()) << rendered.message();
  expect_agreement(std::string("gltf/float/") + c.name, image);
}

INSTANTIATE_TEST_SUITE_P(Corpus, ModelAgreement, ::testing::ValuesIn(model_cases),
                         [](const ::testing::TestParamInfo<ModelCase>& info) { return std::string(info.param.name); });

#endif  // FACET_HAVE_GLTF_CORPUS

}  // namespace
}  // namespace facet::gles2::test
