// Skinning and morph targets in the GLES2 backend (gles2_backend.h,
// "Deformation"), each test on a picture that a wrong backend gets wrong: a
// quad moved by its joint lands at the pixels its matrix puts it at (weight-0
// influences and the matrix's bottom row ignored), blended joints move it by
// the blend; morphing on the GPU and on the CPU draw the same picture; a tube
// of 200 joints and 4 morph targets, posed, draws as the same tube deformed on
// the CPU and drawn plain, split into palettes and morphed on the CPU under
// strict mode, whole and morphed by the shader otherwise, in one draw or two;
// context loss restores deformed meshes; a skinned draw without matrices is
// the caller's bug. Agreement with the software backend: deformation_agreement_test.cpp.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends/display/png/png_io.h"
#include "backends/gles2/shader_source.h"
#include "bench/mesa_reference/image_diff.h"
#include "runtime/backend/image.h"
#include "runtime/backend/validate.h"
#include "runtime/core/check.h"
#include "tests/gles2/gles2_fixture.h"
#include "tests/gles2/tube_scene.h"
#include "tests/support/srgb.h"

namespace facet::gles2::test {
namespace {

template <class T>
T must(Result<T> result) {
  if (!result) throw std::runtime_error(std::string(error_code_name(result.code())) + ": " + result.error().message);
  return std::move(*result);
}
void must(const Status& status) {
  if (!status) throw std::runtime_error(std::string(error_code_name(status.code())) + ": " + status.message());
}

constexpr Rgba8 clear_value = {0x20, 0x30, 0x40, 0xFF};
constexpr Rgba8 rose = {200, 60, 120, 0xFF};

MaterialDesc unlit_rose() {
  using facet::test::linear_of_stored;
  MaterialDesc m;
  m.base_color = {linear_of_stored(rose.r), linear_of_stored(rose.g), linear_of_stored(rose.b), 1.0f};
  m.unlit = true;
  m.depth_test = false;
  m.cull = CullMode::none;
  return m;
}

// A rectangle of NDC [x0, x1] x [y0, y1] at z 0, as two triangles, every
// vertex with the same 4 influences.
struct SkinnedRect {
  std::vector<float> positions;
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
  SkinnedRect(float x0, float y0, float x1, float y1, std::array<std::uint16_t, 4> j, std::array<float, 4> w) {
    positions = {x0, y0, 0, x1, y0, 0, x1, y1, 0, x0, y0, 0, x1, y1, 0, x0, y1, 0};
    for (int v = 0; v < 6; ++v) {
      joints.insert(joints.end(), j.begin(), j.end());
      weights.insert(weights.end(), w.begin(), w.end());
    }
  }
  MeshDesc desc(std::uint32_t joint_count) const {
    MeshDesc d;
    d.positions = positions.data();
    d.vertex_count = 6;
    d.joints = joints.data();
    d.weights = weights.data();
    d.joint_count = joint_count;
    d.label = "skinned rect";
    return d;
  }
};

// The picture of `rect` drawn with `matrices`, 16 x 16, identity camera.
Image draw_rect(Gles2Backend& backend, const SkinnedRect& rect, const std::vector<glm::mat4>& matrices) {
  Image image = must(Image::create(16, 16, PixelFormat::xrgb8888));
  RenderTarget target;
  target.color = image.surface();
  DrawDesc draw;
  draw.mesh = must(backend.create_mesh(rect.desc(std::uint32_t(matrices.size()))));
  draw.material = must(backend.create_material(unlit_rose()));
  draw.joint_matrices = matrices.data();
  FrameDesc frame;
  frame.clear.color_value = clear_value;
  must(backend.begin_frame(target, frame));
  backend.draw(draw);
  must(backend.end_frame());
  return image;
}

// Every pixel of [x0, x1) x [y0, y1) rose, the rest the clear colour: the
// rectangle's edges lie on pixel edges, so no pixel is left to a fill rule.
::testing::AssertionResult exactly_covers(const Image& image, int x0, int y0, int x1, int y1) {
  int wrong = 0;
  std::string first;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool inside = x >= x0 && x < x1 && y >= y0 && y < y1;
      const Rgba8 p = image.pixel(x, y), want = inside ? rose : clear_value;
      const bool ok = std::abs(p.r - want.r) <= 1 && std::abs(p.g - want.g) <= 1 && std::abs(p.b - want.b) <= 1;
      if (!ok && wrong++ < 3) first += " (" + std::to_string(x) + ", " + std::to_string(y) + ")";
    }
  if (wrong == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << wrong << " pixels wrong, first" << first;
}

// ---- skinning, analytically ------------------------------------------------

TEST(Gles2Skinning, AQuadMovedByOneJointLandsWhereItsMatrixPutsIt) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  // NDC x [-0.5, 0], y [-0.5, 0.5], all on joint 2; the other influences have
  // weight 0, one of them a joint past joint_count.
  const SkinnedRect rect(-0.5f, -0.5f, 0.0f, 0.5f, {2, 999, 0, 1}, {0.0f, 0.0f, 0.0f, 1.0f});
  SkinnedRect on_joint_2 = rect;
  for (std::size_t v = 0; v < 6; ++v) {
    on_joint_2.joints[4 * v] = 999;  // weight 0
    on_joint_2.joints[4 * v + 3] = 2;
  }
  // Joint 2 turns it a quarter about z, to x [-0.5, 0.5], y [-0.5, 0], then
  // moves it by (0.5, 0.25): x [0, 1], y [-0.25, 0.25], pixels [8, 16) x [6, 10).
  // Its bottom row is not 0 0 0 1, which an affine joint matrix ignores.
  glm::mat4 j2 = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.25f, 0.0f)) *
                 glm::rotate(glm::mat4(1.0f), 1.5707964f, glm::vec3(0, 0, 1));
  j2[0][3] = 0.3f;
  j2[3][3] = 2.0f;
  const glm::mat4 wild = glm::scale(glm::mat4(1.0f), glm::vec3(5.0f));  // joints 0 and 1: visible if used
  const Image image = draw_rect(*backend, on_joint_2, {wild, wild, j2});
  EXPECT_TRUE(exactly_covers(image, 8, 6, 16, 10));
  EXPECT_GE(backend->info().skinned_batches_drawn, 1u);
}

TEST(Gles2Skinning, BlendedJointsMoveTheQuadByTheBlend) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  // NDC x [-0.5, 0], y [0, 0.5], 1/4 on a joint moving by (0.5, 0), 3/4 on one
  // moving by (0, -0.5): by (0.125, -0.375), to x [-0.375, 0.125], y
  // [-0.375, 0.125], pixels [5, 9) x [7, 11).
  const SkinnedRect rect(-0.5f, 0.0f, 0.0f, 0.5f, {0, 1, 0, 0}, {0.25f, 0.75f, 0.0f, 0.0f});
  const glm::mat4 right = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, 0));
  const glm::mat4 down = glm::translate(glm::mat4(1.0f), glm::vec3(0, -0.5f, 0));
  EXPECT_TRUE(exactly_covers(draw_rect(*backend, rect, {right, down}), 5, 7, 9, 11));
}

// 40 quads without indices, each on a joint of its own that moves it from the
// top-left cell of an 8 x 5 grid to its own (with a weight-0 influence on the
// next quad's joint): under strict mode's palette of 28 joints, two batches.
// Each cell holds its quad's colour, exactly.
TEST(Gles2Skinning, EveryQuadOfASplitMeshTakesItsOwnJoint) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  constexpr std::uint32_t quads = 40, columns = 8;
  using facet::test::linear_of_stored;
  const auto colour_of = [](std::uint32_t q) {
    return Rgba8{std::uint8_t(40 + 5 * q), std::uint8_t(220 - 4 * q), 90, 255};
  };
  std::vector<float> positions, colors, weights;
  std::vector<std::uint16_t> joints;
  std::vector<glm::mat4> matrices;
  for (std::uint32_t q = 0; q < quads; ++q) {
    const SkinnedRect rect(-1.0f, 0.6f, -0.75f, 1.0f, {std::uint16_t(q), std::uint16_t((q + 1) % quads), 0, 0},
                           {1.0f, 0.0f, 0.0f, 0.0f});
    positions.insert(positions.end(), rect.positions.begin(), rect.positions.end());
    joints.insert(joints.end(), rect.joints.begin(), rect.joints.end());
    weights.insert(weights.end(), rect.weights.begin(), rect.weights.end());
    const Rgba8 c = colour_of(q);
    for (int v = 0; v < 6; ++v)
      colors.insert(colors.end(), {linear_of_stored(c.r), linear_of_stored(c.g), linear_of_stored(c.b), 1.0f});
    matrices.push_back(
        glm::translate(glm::mat4(1.0f), glm::vec3(0.25f * float(q % columns), -0.4f * float(q / columns), 0)));
  }
  MeshDesc desc;
  desc.positions = positions.data();
  desc.colors = colors.data();
  desc.vertex_count = 6 * quads;
  desc.joints = joints.data();
  desc.weights = weights.data();
  desc.joint_count = quads;
  desc.label = "quads";
  MaterialDesc white = unlit_rose();
  white.base_color = glm::vec4(1.0f);
  DrawDesc draw;
  draw.mesh = must(backend->create_mesh(desc));
  draw.material = must(backend->create_material(white));
  draw.joint_matrices = matrices.data();
  Image image = must(Image::create(32, 20, PixelFormat::xrgb8888));
  RenderTarget target;
  target.color = image.surface();
  must(backend->begin_frame(target, FrameDesc{}));
  backend->draw(draw);
  must(backend->end_frame());
  int wrong = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgba8 p = image.pixel(x, y), want = colour_of(std::uint32_t(y / 4) * columns + std::uint32_t(x / 4));
      wrong += std::abs(p.r - want.r) > 1 || std::abs(p.g - want.g) > 1 || std::abs(p.b - want.b) > 1;
    }
  EXPECT_EQ(wrong, 0);
  if (quads > backend->info().palette_joints) {
    EXPECT_EQ(backend->info().joint_batches_split, 2u);
  }
}

// ---- morphing on the GPU and on the CPU --------------------------------------

// The tube's first target alone, as one target of positions (room for it on
// the GPU under any limits), and again followed by 7 targets of positions and
// normals that displace nothing: 16 attributes, more than the driver's
// leave (ES 2.0: 1), so morphed on the CPU. The same weight: the same picture.
TEST(Gles2Morph, TheGpuAndTheCpuMorphTheSamePicture) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  TubeModel tube = make_tube(40, 8);
  MeshDesc desc = tube.desc("morphed tube");
  desc.joints = nullptr;
  desc.weights = nullptr;
  desc.joint_count = 0;
  const std::vector<float> zeros(3 * std::size_t(tube.vertex_count), 0.0f);
  std::array<MorphTargetDesc, max_morph_targets> targets;
  targets.fill({zeros.data(), zeros.data()});
  targets[0] = {tube.target_positions[0].data(), nullptr};
  const float weights[max_morph_targets] = {1.0f};
  const std::uint32_t room = backend->info().limits.vertex_attributes - attribute_morph_first;
  if (room >= 2 * max_morph_targets) GTEST_SKIP() << "this driver morphs every mesh on the GPU";

  Image images[2];
  for (int cpu = 0; cpu < 2; ++cpu) {
    desc.morph_targets = targets.data();
    desc.morph_target_count = cpu ? max_morph_targets : 1;
    Image image = must(Image::create(64, 48, PixelFormat::xrgb8888));
    RenderTarget target;
    target.color = image.surface();
    FrameDesc frame;
    frame.camera.view = glm::lookAt(glm::vec3(0, 0.3f, 1.2f), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(0.9f, 64.0f / 48.0f, 0.1f, 10.0f);
    frame.lights.lights[0] = {LightType::directional, glm::vec3(1.0f), glm::vec3(0.3f, -0.5f, -0.8f)};
    frame.lights.count = 1;
    DrawDesc draw;
    draw.mesh = must(backend->create_mesh(desc));
    draw.material = must(backend->create_material(MaterialDesc{}));
    draw.morph_weights = weights;
    draw.morph_weight_count = desc.morph_target_count;
    const std::uint64_t cpu_before = backend->info().cpu_morphed_draws, gpu_before = backend->info().gpu_morphed_draws;
    must(backend->begin_frame(target, frame));
    backend->draw(draw);
    must(backend->end_frame());
    EXPECT_EQ(backend->info().cpu_morphed_draws - cpu_before, cpu ? 1u : 0u);
    EXPECT_EQ(backend->info().gpu_morphed_draws - gpu_before, cpu ? 0u : 1u);
    images[cpu] = std::move(image);
  }
  const Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(images[1], images[0], 2);
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->pixels_off, 0u) << "max " << diff->max_diff;
  const Image base = must(Image::create(64, 48, PixelFormat::xrgb8888));
  EXPECT_NE(images[0].pixels, base.pixels) << "the tube is in the picture";
}

// ---- the tube of 200 joints and 4 morph targets ----------------------------

// How far the backend's deformation is from the CPU's, drawn plain: float
// sums in another order, so a vertex can snap to the next 1/16 pixel, and
// nothing else.
void expect_same_picture(const Image& deformed, const Image& reference, const char* what) {
  const Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(deformed, reference, 24);
  ASSERT_TRUE(diff.ok());
  std::printf("deformed %s%s against the CPU's: off>24 %.3f %% max %d psnr %.2f dB\n", strict_run() ? "strict." : "",
              what, diff->off_percent(), diff->max_diff, diff->psnr_db);
  EXPECT_LE(diff->off_percent(), 0.2) << what;
  EXPECT_GE(diff->psnr_db, 40.0) << what;
  if (env_is_one("FACET_KEEP_AGREEMENT_IMAGES")) {  // in the working directory, to look at
    const std::string stem = std::string(strict_run() ? "strict." : "") + what;
    Image copy = deformed;
    (void)write_png(stem + ".gles2.png", copy.surface());
  }
}

class Gles2Tube : public ::testing::TestWithParam<Shading> {};

TEST_P(Gles2Tube, DrawsAsTheTubeDeformedOnTheCpu) {
  const Shading shading = GetParam();
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  TubeModel tube = make_tube();
  ASSERT_EQ(tube.joint_count, 200u);
  const Gles2Info& info = backend->info();
  const Image reference = must(render_tube(*backend, tube, {.shading = shading, .reference = true}));
  const Image deformed = must(render_tube(*backend, tube, {.shading = shading}));
  expect_same_picture(deformed, reference, shading == Shading::flat ? "tube flat" : "tube");
  const bool split = tube.joint_count > info.palette_joints;
  const bool cpu_morph = 2 * tube_targets > info.limits.vertex_attributes - attribute_morph_first;
  std::printf(
      "tube: palette %u joints, %u batches split, %llu skinned batches drawn, %llu cpu / %llu gpu morphed, "
      "%llu flat on the cpu\n",
      info.palette_joints, info.joint_batches_split, (unsigned long long)info.skinned_batches_drawn,
      (unsigned long long)info.cpu_morphed_draws, (unsigned long long)info.gpu_morphed_draws,
      (unsigned long long)info.cpu_deformed_flat_draws);
  if (strict_run()) {
    EXPECT_EQ(info.palette_joints, 28u) << "128 vectors less the rest of the worst vertex shader, 3 a joint";
    EXPECT_TRUE(split);
    EXPECT_TRUE(cpu_morph);
  }
  if (shading == Shading::flat) {
    EXPECT_EQ(info.cpu_deformed_flat_draws, 1u);
    return;
  }
  EXPECT_EQ(info.joint_batches_split > 1, split);
  EXPECT_EQ(info.cpu_morphed_draws, cpu_morph ? 1u : 0u);
  EXPECT_EQ(info.gpu_morphed_draws, cpu_morph ? 0u : 1u);
  EXPECT_EQ(info.skinned_batches_drawn, split ? info.joint_batches_split : 1u);
}

INSTANTIATE_TEST_SUITE_P(Gles2, Gles2Tube, ::testing::Values(Shading::gouraud, Shading::flat, Shading::phong),
                         [](const ::testing::TestParamInfo<Shading>& info) {
                           return std::string(info.param == Shading::gouraud ? "gouraud"
                                              : info.param == Shading::flat  ? "flat"
                                                                             : "phong");
                         });

// Draws of part of a split mesh: its batches' shares, each with its palette.
TEST(Gles2TubeRange, TwoDrawsOfHalvesAreTheWholeDraw) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  TubeModel tube = make_tube();
  const Image whole = must(render_tube(*backend, tube, {}));
  // Inside a batch under strict mode's 28 joints (about 24 segments a batch),
  // at a triangle boundary: 3 x 2 x 8 indices a segment.
  const std::uint32_t split_at = 3 * 2 * 8 * 37 + 3 * 5;
  const Image halves = must(render_tube(*backend, tube, {.split_at = split_at}));
  const Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(halves, whole, 0);
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->max_diff, 0);
}

// Frames of other poses and weights: nothing kept from the frame before
// shows, and an unmorphed draw of a morphed mesh is the base mesh.
TEST(Gles2TubeRange, EachFrameHasItsOwnPoseAndWeights) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  TubeModel tube = make_tube();
  for (const TubeFrame frame : {TubeFrame{.phase = 1.5f}, TubeFrame{.morphed = false}, TubeFrame{.phase = 3.0f}}) {
    TubeFrame reference = frame;
    reference.reference = true;
    expect_same_picture(must(render_tube(*backend, tube, frame)), must(render_tube(*backend, tube, reference)),
                        frame.morphed ? "tube posed again" : "tube unmorphed");
  }
}

// ---- context loss ----------------------------------------------------------

TEST(Gles2DeformationLoss, DeformedMeshesAreUploadedAgainEvenWithoutCopies) {
  for (const bool keep_copies : {true, false}) {
    SCOPED_TRACE(keep_copies ? "keep_copies" : "no copies");
    Gles2BackendDesc desc;
    desc.keep_copies = keep_copies;
    std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
    if (!backend) return;
    TubeModel tube = make_tube();
    const MeshDesc mesh_desc = tube.desc();
    std::vector<glm::mat4> joints;
    tube_pose(tube, 0.0f, joints);
    DrawDesc draw;
    draw.mesh = must(backend->create_mesh(mesh_desc));
    draw.material = must(backend->create_material(MaterialDesc{}));
    draw.joint_matrices = joints.data();
    draw.morph_weights = tube_weights.data();
    draw.morph_weight_count = tube_targets;
    MaterialDesc flat;
    flat.shading = Shading::flat;
    DrawDesc flat_draw = draw;
    flat_draw.material = must(backend->create_material(flat));
    flat_draw.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, -0.3f, 0));
    Image before = must(Image::create(80, 60, PixelFormat::xrgb8888)), after = before;
    const auto frame = [&](Image& image) {
      RenderTarget target;
      target.color = image.surface();
      FrameDesc f;
      f.camera.projection = glm::perspective(0.8f, 80.0f / 60.0f, 0.1f, 10.0f);
      f.camera.view = glm::lookAt(glm::vec3(0, 0.2f, 2.2f), glm::vec3(0), glm::vec3(0, 1, 0));
      f.lights.lights[0] = {LightType::directional, glm::vec3(1.0f), glm::vec3(0.2f, -0.4f, -0.9f)};
      f.lights.count = 1;
      must(backend->begin_frame(target, f));
      backend->draw(draw);
      backend->draw(flat_draw);
      must(backend->end_frame());
    };
    frame(before);
    ASSERT_TRUE(backend->context().recreate().ok());
    frame(after);
    EXPECT_EQ(backend->info().contexts_restored, 1u);
    const Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(after, before, 0);
    ASSERT_TRUE(diff.ok());
    EXPECT_EQ(diff->max_diff, 0);
  }
}

// ---- the caller's bugs -----------------------------------------------------

struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void throwing_check_handler(const char*, const char* message, const char*, int) {
  throw CheckFailure(message);
}

TEST(Gles2DeformationBadInput, ASkinnedDrawWithoutJointMatricesIsACheckedCallersBug) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const SkinnedRect rect(-0.5f, -0.5f, 0.5f, 0.5f, {0, 0, 0, 0}, {1, 0, 0, 0});
  DrawDesc draw;
  draw.mesh = must(backend->create_mesh(rect.desc(1)));
  draw.material = must(backend->create_material(unlit_rose()));
  const float weights[2] = {1, 1};
  Image image = must(Image::create(4, 4, PixelFormat::xrgb8888));
  RenderTarget target;
  target.color = image.surface();
  must(backend->begin_frame(target, FrameDesc{}));
  const CheckHandler previous = set_check_handler(throwing_check_handler);
  EXPECT_THROW(backend->draw(draw), CheckFailure);
  const glm::mat4 identity(1.0f);
  draw.joint_matrices = &identity;
  draw.morph_weights = weights;
  draw.morph_weight_count = 2;  // the mesh has no targets
  EXPECT_THROW(backend->draw(draw), CheckFailure);
  set_check_handler(previous);
  draw.morph_weight_count = 0;
  backend->draw(draw);
  EXPECT_TRUE(backend->end_frame().ok());
}

TEST(Gles2DeformationBadInput, MeshesAreRefusedAsValidationRefusesThem) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  SkinnedRect rect(-0.5f, -0.5f, 0.5f, 0.5f, {0, 3, 0, 0}, {0.5f, 0.5f, 0, 0});
  const MeshDesc past_joint_count = rect.desc(3);
  MeshDesc no_weights = rect.desc(4);
  no_weights.weights = nullptr;
  for (const MeshDesc& desc : {past_joint_count, no_weights}) {
    const Result<MeshHandle> mesh = backend->create_mesh(desc);
    ASSERT_FALSE(mesh.ok());
    const Status expected = validate_mesh_desc(desc);
    ASSERT_FALSE(expected.ok());
    EXPECT_EQ(mesh.code(), expected.code());
    EXPECT_EQ(mesh.error().message, expected.message());
  }
}

}  // namespace
}  // namespace facet::gles2::test
