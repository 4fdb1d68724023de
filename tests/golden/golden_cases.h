// The golden scenes and corpus models, one list for every test that draws them:
// the software backend's golden tests (tests/apps/golden_scenes_test.cpp,
// gltf_golden_test.cpp) and the GLES2 backend's agreement with their references
// (tests/gles2/agreement_test.cpp). A case added here is checked by all three.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>

namespace facet::test {

// A built-in demo scene at an odd size (no row a multiple of 4 or 8 bytes),
// drawn at one frame of its animation.
struct SceneCase {
  const char* scene;
  std::int32_t width, height;
  std::uint32_t frame;
};

inline void PrintTo(const SceneCase& c, std::ostream* out) { *out << c.scene << " " << c.width << "x" << c.height; }

inline constexpr SceneCase scene_cases[] = {
    {"fixture_f", 61, 37, 0},
    {"cube", 161, 121, 2},
    {"icosphere", 201, 113, 11},
    {"triangles", 177, 99, 13},
    {"procedural", 163, 119, 9},
    {"tentacle", 121, 161, 30},  // skinned and morphed (the breath at its fullest)
};

// A corpus model (FACET_GLTF_CORPUS, and the benchmark scene beside it), drawn
// as the tools draw it (apps/common/gltf_view.h).
struct ModelCase {
  const char* name;  // of the reference
  const char* path;  // under the corpus directory
  std::optional<std::uint32_t> camera;
  std::optional<std::uint32_t> scene;
  std::int32_t width = 201, height = 151;  // odd: no row a multiple of 4 or 8 bytes
};

inline void PrintTo(const ModelCase& c, std::ostream* out) { *out << c.name; }

inline const ModelCase model_cases[] = {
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

// An animated model of tests/data/animation (copied from the corpus with its
// licence, so these run on every CI machine), drawn as facet-render --sheet
// draws it: `columns` x `rows` frames of tile_width x tile_height, 1/fps s
// apart from 0, every animation playing, the camera framing the whole motion.
struct AnimatedCase {
  const char* name;  // of the reference, under animated/
  const char* path;  // under tests/data/animation
  std::uint32_t columns = 4, rows = 2;
  double fps = 2.0;
  std::int32_t tile_width = 81, tile_height = 61;  // odd, as above
};

inline void PrintTo(const AnimatedCase& c, std::ostream* out) { *out << c.name; }

inline const AnimatedCase animated_cases[] = {
    {"box_animated", "sample-assets/BoxAnimated/BoxAnimated.gltf", 4, 2, 2.0},
    {"interpolation_test", "sample-assets/InterpolationTest/InterpolationTest.gltf", 4, 2, 4.5, 121, 91},
    {"rigged_simple", "sample-assets/RiggedSimple/RiggedSimple.gltf", 4, 2, 3.5},
    {"simple_skin", "sample-assets/SimpleSkin/SimpleSkin.gltf", 4, 2, 1.5},
    {"simple_morph", "sample-assets/SimpleMorph/SimpleMorph.gltf", 4, 2, 2.0},
    {"animated_morph_cube", "sample-assets/AnimatedMorphCube/AnimatedMorphCube.gltf", 4, 2, 2.0},
    // Rotation keys as normalized shorts.
    {"sampler_type_short", "asset-generator/Animation_SamplerType/Animation_SamplerType_02.gltf", 4, 2, 2.0},
};

}  // namespace facet::test
