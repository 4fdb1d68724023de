// The shaders themselves: every kind of feature set compiles and links as GLSL
// ES 1.00 on an ES 2.0 context and fits the limits it is held to; a broken
// source comes back with the stage, the feature set and the driver's log; and
// the scene that takes every path of the software backend (every light kind,
// highlights, flat and Phong faces, two-sided faces, lines, points, mipmaps,
// blending, alpha tests) is drawn by both backends in this process to the
// agreement bar, in every shading override. Also: the pbuffer context draws as
// the surfaceless one does.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "backends/display/png/png_io.h"
#include "backends/gles2/egl_context.h"
#include "backends/gles2/gl_caps.h"
#include "backends/gles2/shader_cache.h"
#include "backends/gles2/shader_source.h"
#include "backends/soft/soft_backend.h"
#include "bench/mesa_reference/image_diff.h"
#include "runtime/backend/image.h"
#include "tests/gles2/gles2_fixture.h"
#include "tests/soft/every_path_scene.h"

namespace facet::gles2::test {
namespace {

// A base feature set and each feature on top of it, alone and all together,
// for every kind of lighting: what a frame can ask for, without 2^n programs.
std::vector<ShaderFeatures> feature_sets(bool mediump, bool area_lod) {
  std::vector<ShaderFeatures> sets;
  for (Lighting lighting : {Lighting::none, Lighting::vertex, Lighting::pixel, Lighting::face}) {
    ShaderFeatures base;
    base.lighting = lighting;
    base.mediump = mediump;
    sets.push_back(base);
    const auto with = [&](auto change) {
      ShaderFeatures f = base;
      change(f);
      sets.push_back(f);
    };
    with([&](ShaderFeatures& f) { f.textured = true, f.area_lod = area_lod, f.slant_lod = !area_lod; });
    with([](ShaderFeatures& f) { f.alpha_test = true; });
    with([](ShaderFeatures& f) { f.point_size = true; });
    if (lighting == Lighting::none) continue;
    with([](ShaderFeatures& f) { f.two_sided = true; });
    with([](ShaderFeatures& f) { f.specular = true, f.directional_lights = 1; });
    with([](ShaderFeatures& f) { f.directional_lights = 2, f.point_lights = 1, f.spot_lights = 1; });
    with([&](ShaderFeatures& f) {
      f.textured = f.alpha_test = f.two_sided = f.specular = true;
      f.area_lod = area_lod, f.slant_lod = !area_lod;
      f.directional_lights = 1, f.point_lights = 1, f.spot_lights = 1;
    });
    // The most a frame has: every light a spot light.
    if (lighting != Lighting::pixel) with([](ShaderFeatures& f) { f.specular = true, f.spot_lights = 8; });
  }
  // Deformation: every set above skinned by the minimums' palette and morphed
  // by 4 targets of positions and normals (the GPU's where the driver has 15
  // attributes), and each kind of lighting skinned alone and morphed within the
  // minimums' attributes (1 target of positions).
  const std::size_t undeformed = sets.size();
  for (std::size_t i = 0; i < undeformed; ++i) {
    ShaderFeatures f = sets[i];
    f.skinned = true, f.joints = 28;
    f.morph_targets = 4, f.morph_positions = f.morph_normals = true;
    sets.push_back(f);
    ShaderFeatures base;
    base.lighting = sets[i].lighting;
    base.mediump = mediump;
    if (!(sets[i] == base)) continue;
    f = base;
    f.skinned = true, f.joints = 4;
    sets.push_back(f);
    f = base;
    f.morph_targets = 1, f.morph_positions = true;
    sets.push_back(f);
  }
  return sets;
}

TEST(Gles2Shaders, EveryKindOfFeatureSetCompilesAndFitsTheMinimums) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const Gles2Limits minimums = es2_minimum_limits(backend->info().limits);
  for (bool strict : {false, true}) {
    for (const ShaderFeatures& f : feature_sets(strict, !strict)) {
      SCOPED_TRACE(describe(f));
      Result<ShaderProgram> program = build_program(vertex_shader_source(f), fragment_shader_source(f), describe(f));
      ASSERT_TRUE(program.ok()) << program.error().message;
      EXPECT_GT(program->model_view_projection, -1) << "the position's matrix is a live uniform";
      if (f.skinned) {
        EXPECT_GT(program->joints, -1) << "the palette is a live uniform";
      }
      if (f.morph_targets) {
        EXPECT_GT(program->morph_weights, -1) << "the morph weights are a live uniform";
      }
      glDeleteProgram(program->program);
      EXPECT_LE(vertex_uniform_vectors(f), minimums.vertex_uniform_vectors);
      EXPECT_LE(varying_vectors(f), minimums.varying_vectors);
      if (f.lighting == Lighting::pixel) {
        EXPECT_LE(fragment_uniform_vectors(f), minimums.fragment_uniform_vectors);
      }
    }
  }
}

TEST(Gles2Shaders, ACompileFailureNamesTheStageTheFeatureSetAndTheLog) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  ShaderFeatures f;
  f.textured = true;
  const std::string broken = fragment_shader_source(f) + "\nthis is not GLSL;\n";
  Result<ShaderProgram> program = build_program(vertex_shader_source(f), broken, describe(f));
  ASSERT_FALSE(program.ok());
  EXPECT_EQ(program.code(), ErrorCode::unsupported);
  const std::string& message = program.error().message;
  EXPECT_NE(message.find("fragment shader"), std::string::npos) << message;
  EXPECT_NE(message.find("[unlit textured]"), std::string::npos) << message;
  EXPECT_NE(message.find("does not compile: "), std::string::npos) << message;
  EXPECT_GT(message.size(), message.find("does not compile: ") + 20) << "the driver's log follows: " << message;
}

// Per-pixel lighting needs the lights in the fragment stage: with 16 vectors
// there, a handful of lights fit and eight spot lights do not.
TEST(Gles2Shaders, FragmentUniformsCountTheLightsAsTheyArePacked) {
  ShaderFeatures f;
  f.lighting = Lighting::pixel;
  f.specular = true;
  f.directional_lights = 2;
  EXPECT_EQ(fragment_uniform_vectors(f), 3u + 4u);
  f.textured = f.area_lod = f.alpha_test = true;
  EXPECT_EQ(fragment_uniform_vectors(f), 3u + 4u + 3u);
  f.directional_lights = 0;
  f.spot_lights = 8;
  EXPECT_GT(fragment_uniform_vectors(f), 16u);
}

// The palette takes what the most demanding vertex shader of every other
// feature leaves, 3 vectors a joint: 28 joints of ES 2.0's 128 vectors, and
// that shader with a full palette fits them.
TEST(Gles2Shaders, ThePaletteFillsTheVertexUniformsTheRestLeaves) {
  EXPECT_EQ(palette_joints(128), 28u);
  EXPECT_EQ(palette_joints(4096), max_mesh_joints) << "no more than a mesh may have";
  EXPECT_EQ(palette_joints(40), 0u);
  ShaderFeatures most;
  most.lighting = Lighting::vertex;
  most.specular = most.point_size = most.textured = most.slant_lod = true;
  most.spot_lights = 8;
  most.morph_targets = 8, most.morph_positions = true;
  most.skinned = true;
  most.joints = std::uint16_t(palette_joints(128));
  EXPECT_EQ(vertex_uniform_vectors(most), 128u);
  most.joints = 0;
  most.skinned = false;
  EXPECT_EQ(vertex_uniform_vectors(most), 128u - 3u * 28u);
}

constexpr std::int32_t width = 97, height = 61;

// The scene's far plane (30) cuts its ground, whose far edge then runs along a
// row of pixel centres: the software backend snaps the clipped vertices to its
// 1/16-pixel grid, GL clips after the vertex shader has snapped, so they put that
// edge half a row apart. Moved to 100, past everything, so that this compares
// shading rather than that one row. The near plane still clips.
void far_plane_past_the_scene(glm::mat4& projection) {
  const float n = 0.1f, f = 100.0f;
  projection[2][2] = -(f + n) / (f - n);
  projection[3][2] = -2 * f * n / (f - n);
}

Image render_every_path(Backend& backend, PixelFormat format, ShadingOverride shading, bool opaque_first) {
  facet::test::EveryPathScene scene(backend);
  Image image = *Image::create(width, height, format);
  RenderTarget target;
  target.color = image.surface();
  target.dither = format == PixelFormat::rgb565;
  FrameDesc frame = scene.frame();
  frame.shading_override = shading;
  far_plane_past_the_scene(frame.camera.projection);
  for (int f = 0; f < 3; ++f) {  // frame 2: the last drawn, flat ground on odd frames
    EXPECT_TRUE(backend.begin_frame(target, frame).ok());
    scene.draw(
        f, [](facet::test::EveryPathScene::Part) {}, opaque_first);
    const Status ended = backend.end_frame();
    EXPECT_TRUE(ended.ok()) << ended.message();
  }
  return image;
}

TEST(Gles2EveryPath, TheSceneOfEveryPathAgreesWithTheSoftwareBackend) {
  std::unique_ptr<Gles2Backend> gles2 = create_backend_or_skip();
  if (!gles2) return;
  for (PixelFormat format : {PixelFormat::xrgb8888, PixelFormat::rgb565})
    for (ShadingOverride shading : {ShadingOverride::none, ShadingOverride::gouraud, ShadingOverride::phong}) {
      SCOPED_TRACE(std::string(pixel_format_name(format)) + " shading override " +
                   std::to_string(static_cast<int>(shading)));
      soft::SoftBackend soft;
      Image expected = render_every_path(soft, format, shading, true);
      Image actual = render_every_path(*gles2, format, shading, true);
      const Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(actual, expected, 24);
      ASSERT_TRUE(diff.ok());
      std::printf("every path %s/%d: off>24 %.2f %% max %d psnr %.2f dB\n", pixel_format_name(format),
                  static_cast<int>(shading), diff->off_percent(), diff->max_diff, diff->psnr_db);
      // Strict mode has no OES_texture_npot: the quad's 7x5 texture repeats, so it
      // is resized to 8x8 (gles2_texture.h), a different texture sampled across
      // the whole quad (1.4 % off, 38 dB against the float build's software
      // backend, 1.5 % and 34.3 dB against the fixed build's). The bar allows
      // that quad's share of the picture.
      const bool resized = strict_run();
      if (resized) {
        EXPECT_GE(gles2->info().textures_resized, 1u);
      }
      EXPECT_LE(diff->off_percent(), resized ? 2.0 : 1.0);
      EXPECT_GE(diff->psnr_db, resized ? 33.0 : 35.0);
      if (std::getenv("FACET_KEEP_AGREEMENT_IMAGES")) {
        const std::string stem =
            std::string("every_path_") + pixel_format_name(format) + "_" + std::to_string(static_cast<int>(shading));
        (void)write_png(stem + ".gles2.png", actual.surface());
        (void)write_png(stem + ".soft.png", expected.surface());
      }
    }
}

// The pbuffer fallback draws what the surfaceless context draws.
TEST(Gles2Contexts, APbufferContextDrawsAsTheSurfacelessOneDoes) {
  std::unique_ptr<Gles2Backend> surfaceless = create_backend_or_skip();
  if (!surfaceless) return;
  EglContextDesc pbuffer_desc;
  pbuffer_desc.surface = EglSurfaceKind::pbuffer;
  Result<std::unique_ptr<EglContext>> pbuffer = EglContext::create(pbuffer_desc);
  if (!pbuffer) GTEST_SKIP() << "no pbuffer config on this display: " << pbuffer.error().message;
  EXPECT_STREQ((*pbuffer)->name(), "EGL pbuffer");
  Gles2BackendDesc desc;
  desc.context = pbuffer->get();
  Result<std::unique_ptr<Gles2Backend>> on_pbuffer = Gles2Backend::create(desc);
  ASSERT_TRUE(on_pbuffer.ok()) << on_pbuffer.error().message;
  EXPECT_EQ((*on_pbuffer)->info().context, "EGL pbuffer");
  const Image a = render_every_path(*surfaceless, PixelFormat::xrgb8888, ShadingOverride::none, false);
  const Image b = render_every_path(**on_pbuffer, PixelFormat::xrgb8888, ShadingOverride::none, false);
  const Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(a, b, 0);
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->max_diff, 0);
}

}  // namespace
}  // namespace facet::gles2::test
