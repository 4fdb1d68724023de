// Golden contact sheets of the animated models in tests/data/animation (keyframed
// nodes, skins, morph targets), drawn as facet-render --sheet draws them on the
// software backend, each looked at before it was committed. One reference set
// per build of facet::real; the fixed-point set must hold on every CPU. Every
// sheet is drawn in every output mode of tests/apps/output_modes.h.
#include <gtest/gtest.h>

#include <string>

#include "apps/common/frame_sequence.h"
#include "apps/common/gltf_view.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/math/real.h"
#include "tests/apps/output_modes.h"
#include "tests/golden/golden.h"
#include "tests/golden/golden_cases.h"

namespace facet::apps {
namespace {

using test::AnimatedCase;

class AnimatedGolden : public ::testing::TestWithParam<AnimatedCase> {};

TEST_P(AnimatedGolden, SheetMatchesReferenceInEveryOutputMode) {
  const AnimatedCase& c = GetParam();
  Result<LoadedScene> loaded = load_gltf(std::string(FACET_SOURCE_DIR) + "/tests/data/animation/" + c.path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_FALSE(loaded->scene.animations.empty());
  const Rgba8 background{0x40, 0x40, 0x40, 0xFF};
  for (const test::OutputMode& mode : test::output_modes) {
    SCOPED_TRACE(std::string("output mode ") + mode.name);
    Scene scene = loaded->scene;
    test::ModeRender render(mode, c.tile_width, c.tile_height, PixelFormat::xrgb8888);
    Result<ContactSheet> sheet =
        ContactSheet::create({c.columns, c.rows}, c.tile_width, c.tile_height, PixelFormat::xrgb8888, background);
    ASSERT_TRUE(sheet.ok());
    GltfView view(render.backend());
    GltfViewOptions options;
    options.background = background;
    options.framed_bounds = bounds_over_frames(scene, scene.default_scene, 0.0, c.fps, sheet->tiles());
    ASSERT_TRUE(view.prepare(scene, options, float(c.tile_width) / float(c.tile_height)).ok());
    for (std::uint32_t i = 0; i < sheet->tiles(); ++i) {
      pose_scene_at(scene, frame_time(0.0, c.fps, i));
      const Status rendered = view.render(render.target());
      ASSERT_TRUE(rendered.ok()) << rendered.message();
      sheet->place(i, render.logical_image().surface());
    }
    EXPECT_TRUE(matches_golden(sheet->image().surface(),
                               std::string("animated/") + (real_is_fixed ? "fixed/" : "float/") + c.name));
  }
}

INSTANTIATE_TEST_SUITE_P(Models, AnimatedGolden, ::testing::ValuesIn(test::animated_cases),
                         [](const ::testing::TestParamInfo<AnimatedCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace facet::apps
