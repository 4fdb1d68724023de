// Golden images of a representative set of corpus models (FACET_GLTF_CORPUS and
// the benchmark scene beside it), drawn the way the tools draw them
// (apps/common/gltf_view.h) on the software backend: each one was looked at next
// to the model's own screenshot before it was committed. One reference set per
// build of facet::real; the fixed-point set must hold on every CPU. Each model
// is drawn in every output mode of tests/apps/output_modes.h (band mode, rotated
// outputs) and compared with the same reference.
#include <gtest/gtest.h>

#include <optional>
#include <ostream>
#include <string>
#include <tuple>

#include "apps/common/gltf_view.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/image.h"
#include "runtime/math/real.h"
#include "tests/apps/output_modes.h"
#include "tests/golden/golden.h"
#include "tests/golden/golden_cases.h"
#include "tests/support/test_paths.h"

namespace facet::apps {
namespace {

using test::model_cases;
using test::ModelCase;

class GltfGolden : public ::testing::TestWithParam<ModelCase> {};

// The model is loaded once and drawn in every output mode, each compared with
// the one reference.
TEST_P(GltfGolden, MatchesReferenceInEveryOutputMode) {
  const ModelCase& c = GetParam();
  Result<LoadedScene> loaded = load_gltf(facet::test::gltf_corpus_dir() + "/" + c.path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  for (const test::OutputMode& mode : test::output_modes) {
    SCOPED_TRACE(std::string("output mode ") + mode.name);
    test::ModeRender render(mode, c.width, c.height, PixelFormat::xrgb8888);
    GltfView view(render.backend());
    GltfViewOptions options;
    options.camera = c.camera;
    options.scene = c.scene;
    options.background = {0x40, 0x40, 0x40, 0xFF};
    const Status prepared = view.prepare(loaded->scene, options, float(c.width) / float(c.height));
    ASSERT_TRUE(prepared.ok()) << prepared.message();
    const Status rendered = view.render(render.target());
    ASSERT_TRUE(rendered.ok()) << rendered.message();
    EXPECT_GT(render.backend().stats().pixels_written, 0u);
    EXPECT_TRUE(matches_golden(render.logical_image().surface(),
                               std::string("gltf/") + (real_is_fixed ? "fixed/" : "float/") + c.name));
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, GltfGolden, ::testing::ValuesIn(model_cases),
                         [](const ::testing::TestParamInfo<ModelCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace facet::apps
