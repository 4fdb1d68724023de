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
#include "runtime/math/real.h"
#include "runtime/render/image.h"
#include "tests/apps/output_modes.h"
#include "tests/golden/golden.h"

namespace facet::apps {
namespace {

struct ModelCase {
  const char* name;  // of the reference
  const char* path;  // under the corpus directory
  std::optional<std::uint32_t> camera;
  std::optional<std::uint32_t> scene;
  std::int32_t width = 201, height = 151;  // odd: no row a multiple of 4 or 8 bytes
};

void PrintTo(const ModelCase& c, std::ostream* out) { *out << c.name; }

const ModelCase model_cases[] = {
    {"box", "sample-assets/Box/glTF/Box.gltf", {}, {}},
    {"box_textured", "sample-assets/BoxTextured/glTF-Binary/BoxTextured.glb", {}, {}},
    {"box_vertex_colors", "sample-assets/BoxVertexColors/glTF/BoxVertexColors.gltf", {}, {}},
    {"duck", "sample-assets/Duck/glTF-Binary/Duck.glb", {}, {}},
    {"duck_quantized", "sample-assets/Duck/glTF-Quantized/Duck.gltf", {}, {}},
    {"cameras_perspective", "sample-assets/Cameras/glTF/Cameras.gltf", 0u, {}},
    {"cameras_orthographic", "sample-assets/Cameras/glTF/Cameras.gltf", 1u, {}},
    {"mesh_primitive_modes", "sample-assets/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf", {}, {}},
    {"multiple_scenes_0", "sample-assets/MultipleScenes/glTF/MultipleScenes.gltf", {}, 0u},  // not the default scene
    {"orientation", "sample-assets/OrientationTest/glTF-Binary/OrientationTest.glb", {}, {}},
    {"sparse_accessor", "sample-assets/SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf", {}, {}},
    {"texture_coordinates", "sample-assets/TextureCoordinateTest/glTF/TextureCoordinateTest.gltf", {}, {}},
    {"texture_settings", "sample-assets/TextureSettingsTest/glTF-Binary/TextureSettingsTest.glb", {}, {}},
    {"texture_transform", "sample-assets/TextureTransformTest/glTF/TextureTransformTest.gltf", {}, {}},
    {"two_sided_plane", "sample-assets/TwoSidedPlane/glTF/TwoSidedPlane.gltf", {}, {}},
    {"unlit", "sample-assets/UnlitTest/glTF-Binary/UnlitTest.glb", {}, {}},
    {"vertex_color", "sample-assets/VertexColorTest/glTF/VertexColorTest.gltf", {}, {}},
    // glTF BLEND: alpha from the factor; from vertex colour times texture; from all three.
    {"alpha_blend_factor", "asset-generator/Positive/Material_AlphaBlend/Material_AlphaBlend_02.gltf", {}, {}},
    {"alpha_blend_vertex_texture", "asset-generator/Positive/Material_AlphaBlend/Material_AlphaBlend_03.gltf", {}, {}},
    {"alpha_blend_all", "asset-generator/Positive/Material_AlphaBlend/Material_AlphaBlend_06.gltf", {}, {}},
    // Its camera's aspect ratio is 5:3 (the peers' 800x480), which the image keeps.
    {"sphere10k_textured", "../bench/sphere10k-textured.gltf", {}, {}, 205, 123},
};

class GltfGolden : public ::testing::TestWithParam<ModelCase> {};

// The model is loaded once and drawn in every output mode, each compared with
// the one reference.
TEST_P(GltfGolden, MatchesReferenceInEveryOutputMode) {
  const ModelCase& c = GetParam();
  Result<LoadedScene> loaded = load_gltf(std::string(FACET_GLTF_CORPUS) + "/" + c.path);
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
