// Golden images of the demo scenes on the soft backend, at odd sizes (so no row
// length is a multiple of 4 or 8), in XRGB8888 and in RGB565 with and without
// dither. The undithered RGB565 render is checked against the XRGB8888
// reference: encoding a colour to 565 truncates it, so the two must agree once
// the reference is re-encoded, as the harness does (not for the particle
// scenes, which blend: see blended_8888_variants). Every variant runs in every
// output mode of tests/apps/output_modes.h (band mode, rotated outputs)
// against the same reference: band mode must give full mode's bytes, and
// dither stays keyed to logical pixels whatever the rotation.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <ostream>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "apps/common/demo_scene.h"
#include "runtime/backend/image.h"
#include "runtime/math/real.h"
#include "tests/apps/output_modes.h"
#include "tests/golden/golden.h"
#include "tests/golden/golden_cases.h"

namespace facet::apps {
namespace {

using test::scene_cases;
using test::SceneCase;

struct Variant {
  const char* name;
  PixelFormat format;
  bool dither;
  const char* reference_suffix;  // which reference it compares with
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

// Scenes that blend (the particle scenes): blending reads back the target's
// stored colour (docs/MATERIALS.md), which a 565 target has already
// truncated, so undithered 565 renders are not the 8888 reference re-encoded;
// they have a reference of their own, which bgr565 and rgb565_be (the same
// bits in another order) share. Cases without 565 references
// (SceneCase::rgb565 false) take only the first three.
constexpr Variant blended_8888_variants[] = {
    {"xrgb8888", PixelFormat::xrgb8888, false, ""},
    {"argb8888", PixelFormat::argb8888, false, ""},
    {"abgr8888", PixelFormat::abgr8888, false, ""},
};
constexpr Variant blended_565_variants[] = {
    {"rgb565", PixelFormat::rgb565, false, "_rgb565"},
    {"bgr565", PixelFormat::bgr565, false, "_rgb565"},
    {"rgb565_be", PixelFormat::rgb565_be, false, "_rgb565"},
    {"rgb565_dither", PixelFormat::rgb565, true, "_rgb565_dither"},
    {"rgb565_be_dither", PixelFormat::rgb565_be, true, "_rgb565_dither"},
};

std::vector<test::SceneCase> particle_cases_in_565() {
  std::vector<test::SceneCase> cases;
  std::copy_if(std::begin(test::particle_scene_cases), std::end(test::particle_scene_cases), std::back_inserter(cases),
               [](const test::SceneCase& c) { return c.rgb565; });
  return cases;
}

// One reference set per build of facet::real: the fixed-point build's images are
// the ones that must be identical on every CPU; the float build has its own.
std::string reference_name(const SceneCase& c, const Variant& v) {
  return std::string("scenes/") + (real_is_fixed ? "fixed/" : "float/") + c.scene + "_" + std::to_string(c.width) +
         "x" + std::to_string(c.height) + v.reference_suffix;
}

// A group of variants, drawn one after the other by one loaded scene.
struct VariantGroup {
  const char* name;
  const Variant* first;
  std::size_t count;
};

void PrintTo(const VariantGroup& g, std::ostream* out) { *out << g.name; }

template <std::size_t N>
constexpr VariantGroup group(const char* name, const Variant (&list)[N]) {
  return {name, list, N};
}

class GoldenScenes : public ::testing::TestWithParam<std::tuple<SceneCase, VariantGroup>> {};

// Each case is drawn in every output mode (tests/apps/output_modes.h) and every
// variant of its group, each compared with its reference: one process for all
// of them, and one load of the scene a mode (a particle scene simulates its
// seconds of warm-up once, not once a variant), which keeps the suite quick
// under qemu.
TEST_P(GoldenScenes, MatchesReferenceInEveryOutputMode) {
  const auto& [scene_case, variants] = GetParam();
  const DemoScene* scene = find_demo_scene(scene_case.scene);
  ASSERT_NE(scene, nullptr);
  for (const test::OutputMode& mode : test::output_modes) {
    SCOPED_TRACE(std::string("output mode ") + mode.name);
    test::ModeRender render(mode, scene_case.width, scene_case.height, variants.first->format);
    Result<std::unique_ptr<DemoInstance>> instance = scene->load(render.backend());
    ASSERT_TRUE(instance.ok()) << instance.error().message;
    for (const Variant& variant : std::span(variants.first, variants.count)) {
      SCOPED_TRACE(std::string("variant ") + variant.name);
      render.use_format(variant.format);
      RenderTarget target = render.target();
      target.dither = variant.dither;
      const Status rendered = (*instance)->render(target, scene_case.frame);
      ASSERT_TRUE(rendered.ok()) << rendered.message();
      EXPECT_TRUE(matches_golden(render.logical_image().surface(), reference_name(scene_case, variant)));
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<GoldenScenes::ParamType>& info) {
  const auto& [scene_case, variants] = info.param;
  return std::string(scene_case.scene) + "_" + variants.name;
}

INSTANTIATE_TEST_SUITE_P(Soft, GoldenScenes,
                         ::testing::Combine(::testing::ValuesIn(scene_cases),
                                            ::testing::Values(group("all_formats", variants))),
                         case_name);

// The particle scenes (runtime/particles/ through the front end), the same
// way, with the blended scenes' variants.
INSTANTIATE_TEST_SUITE_P(Particles, GoldenScenes,
                         ::testing::Combine(::testing::ValuesIn(test::particle_scene_cases),
                                            ::testing::Values(group("8888", blended_8888_variants))),
                         case_name);
INSTANTIATE_TEST_SUITE_P(Particles565, GoldenScenes,
                         ::testing::Combine(::testing::ValuesIn(particle_cases_in_565()),
                                            ::testing::Values(group("565", blended_565_variants))),
                         case_name);

}  // namespace
}  // namespace facet::apps
