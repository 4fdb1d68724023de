// Golden contact sheets of the animated models in tests/data/animation (keyframed
// nodes, skins, morph targets), and of particle emitters in a glTF file (a
// flame carried by an animation), drawn as facet-render --sheet draws them on
// the software backend, each looked at before it was committed. One reference set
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
#include "tests/support/test_paths.h"

namespace facet::apps {
namespace {

using test::AnimatedCase;

class AnimatedGolden : public ::testing::TestWithParam<AnimatedCase> {};

TEST_P(AnimatedGolden, SheetMatchesReferenceInEveryOutputMode) {
  const AnimatedCase& c = GetParam();
  Result<LoadedScene> loaded = load_gltf(facet::test::source_dir() + "/tests/data/animation/" + c.path);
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

// Particles as facet-render --time --sheet draws a file: the systems made and
// uploaded by the view, advanced tile after tile with the scene posed at each
// step (advance_particles), the framing bounds taken over the tiles with the
// particles' own.
class ParticleSheetGolden : public ::testing::TestWithParam<test::ParticleSheetCase> {};

TEST_P(ParticleSheetGolden, SheetMatchesReferenceInEveryOutputMode) {
  const test::ParticleSheetCase& c = GetParam();
  Result<LoadedScene> loaded = load_gltf(facet::test::source_dir() + "/" + c.path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_FALSE(loaded->scene.particle_emitters.empty());
  const Rgba8 background{0x20, 0x28, 0x30, 0xFF};
  for (const test::OutputMode& mode : test::output_modes) {
    SCOPED_TRACE(std::string("output mode ") + mode.name);
    Scene scene = loaded->scene;
    test::ModeRender render(mode, c.tile_width, c.tile_height, PixelFormat::xrgb8888);
    Result<ContactSheet> sheet =
        ContactSheet::create({c.columns, c.rows}, c.tile_width, c.tile_height, PixelFormat::xrgb8888, background);
    ASSERT_TRUE(sheet.ok());
    Result<SceneParticles> framing = SceneParticles::create(scene, scene.default_scene);
    ASSERT_TRUE(framing.ok()) << framing.error().message;
    GltfView view(render.backend());
    GltfViewOptions options;
    options.background = background;
    options.framed_bounds =
        bounds_over_frames(scene, scene.default_scene, c.start, c.fps, sheet->tiles(), std::nullopt, &*framing);
    ASSERT_TRUE(view.prepare(scene, options, float(c.tile_width) / float(c.tile_height)).ok());
    ASSERT_FALSE(view.particles().systems().empty());
    for (std::uint32_t i = 0; i < sheet->tiles(); ++i) {
      advance_particles(scene, view.particles(), frame_time(c.start, c.fps, i));
      ASSERT_GT(view.particles().living(), 0u);
      const Status rendered = view.render(render.target());
      ASSERT_TRUE(rendered.ok()) << rendered.message();
      EXPECT_GT(view.front_end().stats().particle_systems_drawn, 0u);
      sheet->place(i, render.logical_image().surface());
    }
    EXPECT_TRUE(matches_golden(sheet->image().surface(),
                               std::string("animated/") + (real_is_fixed ? "fixed/" : "float/") + c.name));
  }
}

INSTANTIATE_TEST_SUITE_P(Particles, ParticleSheetGolden, ::testing::ValuesIn(test::particle_sheet_cases),
                         [](const ::testing::TestParamInfo<test::ParticleSheetCase>& info) {
                           return std::string(info.param.name);
                         });

INSTANTIATE_TEST_SUITE_P(Models, AnimatedGolden, ::testing::ValuesIn(test::animated_cases),
                         [](const ::testing::TestParamInfo<AnimatedCase>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace facet::apps
