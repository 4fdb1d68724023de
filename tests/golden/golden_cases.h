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
  // Also drawn into RGB565 targets (false: 8888 formats only; see
  // particle_scene_cases).
  bool rgb565 = true;
};

inline void PrintTo(const SceneCase& c, std::ostream* out) { *out << c.scene << " " << c.width << "x" << c.height; }

inline constexpr SceneCase scene_cases[] = {
    {"fixture_f", 61, 37, 0},    {"cube", 161, 121, 2},      {"icosphere", 201, 113, 11}, {"triangles", 177, 99, 13},
    {"procedural", 163, 119, 9}, {"tentacle", 121, 161, 30},  // skinned and morphed (the breath at its fullest)
};

// The particle scenes (apps/common/scene_particles.cpp), drawn as scene_cases
// are, each preset alone at a time that shows it (frame 0 is the scene's own
// start) and all side by side: alpha-blended (fountain, smoke, snow) and
// additive (fireworks, flame, sparks) systems, depth tested against the
// ground and pedestals. Kept apart from scene_cases so that each test names
// them where it takes them (the GLES2 agreement test takes them too).
//
// Not in 565 targets: the smoke, dozens of faint (alpha ~0.05) layers deep.
// Blending reads back the stored 5- and 6-bit channels, so each layer's small
// step is lost to truncation (darker, greener smoke) or, dithered, pushed
// unevenly per channel (magenta smoke): a wrong picture, not a reference.
inline constexpr SceneCase particle_scene_cases[] = {
    {"particles", 241, 181, 0, false},   {"particles_fireworks", 201, 151, 0},    {"particles_flame", 121, 161, 0},
    {"particles_fountain", 161, 121, 0}, {"particles_smoke", 161, 121, 0, false}, {"particles_snow", 201, 151, 0},
    {"particles_sparks", 241, 181, 3},  // 0.6 s after a burst, thrown from the moving emitter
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

// A glTF file with particle emitters (FACET_particle_emitter), drawn as
// facet-render --time start --sheet --fps draws it: its particles stepped on
// tile after tile, the scene posed before every step, the framing camera
// holding the particles of every tile. Paths under the source directory.
struct ParticleSheetCase {
  const char* name;  // of the reference, under animated/
  const char* path;
  double start = 0.25, fps = 4.0;
  std::uint32_t columns = 4, rows = 2;
  std::int32_t tile_width = 161, tile_height = 121;  // odd, as above
};

inline void PrintTo(const ParticleSheetCase& c, std::ostream* out) { *out << c.name; }

inline const ParticleSheetCase particle_sheet_cases[] = {
    // A flame carried across the ground by a translation animation (additive),
    // a fountain beside it (alpha-blended), no camera: the framing camera's.
    {"particles_carried_flame", "tests/apps/data/carried_flame.gltf"},
};

}  // namespace facet::test
