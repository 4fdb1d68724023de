// Golden images of the demo scenes on the soft backend, at odd sizes (so no row
// length is a multiple of 4 or 8), in XRGB8888 and in RGB565 with and without
// dither. The undithered RGB565 render is checked against the XRGB8888
// reference: encoding a colour to 565 truncates it, so the two must agree once
// the reference is re-encoded, as the harness does.
#include <gtest/gtest.h>

#include <string>

#include "apps/common/demo_scene.h"
#include "backends/soft/soft_backend.h"
#include "runtime/math/real.h"
#include "runtime/render/image.h"
#include "tests/golden/golden.h"

namespace facet::apps {
namespace {

struct SceneCase {
  const char* scene;
  std::int32_t width, height;
  std::uint32_t frame;
};

struct Variant {
  const char* name;
  PixelFormat format;
  bool dither;
  const char* reference_suffix;  // which reference it compares with
};

constexpr SceneCase scene_cases[] = {
    {"fixture_f", 61, 37, 0},
    {"cube", 161, 121, 2},
    {"icosphere", 201, 113, 11},
    {"triangles", 177, 99, 13},
    {"procedural", 163, 119, 9},
};

// Every target format, each compared in its own bytes with the one reference.
constexpr Variant variants[] = {
    {"xrgb8888", PixelFormat::xrgb8888, false, ""},
    {"argb8888", PixelFormat::argb8888, false, ""},
    {"abgr8888", PixelFormat::abgr8888, false, ""},
    {"rgb565", PixelFormat::rgb565, false, ""},
    {"bgr565", PixelFormat::bgr565, false, ""},
    {"rgb565_be", PixelFormat::rgb565_be, false, ""},
    {"rgb565_dither", PixelFormat::rgb565, true, "_rgb565_dither"},
    {"rgb565_be_dither", PixelFormat::rgb565_be, true, "_rgb565_dither"},
};

// One reference set per build of facet::real: the fixed-point build's images are
// the ones that must be identical on every CPU; the float build has its own.
std::string reference_name(const SceneCase& c, const Variant& v) {
  return std::string("scenes/") + (real_is_fixed ? "fixed/" : "float/") + c.scene + "_" + std::to_string(c.width) + "x" + std::to_string(c.height) +
         v.reference_suffix;
}

class GoldenScenes : public ::testing::TestWithParam<std::tuple<SceneCase, Variant>> {};

TEST_P(GoldenScenes, MatchesReference) {
  const auto& [scene_case, variant] = GetParam();
  const DemoScene* scene = find_demo_scene(scene_case.scene);
  ASSERT_NE(scene, nullptr);
  soft::SoftBackend backend;
  Result<std::unique_ptr<DemoInstance>> instance = scene->load(backend);
  ASSERT_TRUE(instance.ok()) << instance.error().message;
  Result<Image> image = Image::create(scene_case.width, scene_case.height, variant.format);
  ASSERT_TRUE(image.ok());
  RenderTarget target;
  target.color = image->surface();
  target.dither = variant.dither;
  const Status rendered = (*instance)->render(target, scene_case.frame);
  ASSERT_TRUE(rendered.ok()) << rendered.message();
  EXPECT_TRUE(matches_golden(image->surface(), reference_name(scene_case, variant)));
}

std::string case_name(const ::testing::TestParamInfo<GoldenScenes::ParamType>& info) {
  return std::string(std::get<0>(info.param).scene) + "_" + std::get<1>(info.param).name;
}

INSTANTIATE_TEST_SUITE_P(Soft, GoldenScenes,
                         ::testing::Combine(::testing::ValuesIn(scene_cases), ::testing::ValuesIn(variants)),
                         case_name);

}  // namespace
}  // namespace facet::apps
