// Particles drawn by the software backend through the render front end, in a
// small target: a solid billboard of known size covers exactly the pixels its
// size projects to; every visibility mode (full, band, scanline, band on two
// threads) gives the same bytes with an opaque cube cutting through an
// alpha-blended and an additive system; a frame is the same every time and
// depends on the seed; particles are depth tested against opaque surfaces and
// write no depth themselves.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "backends/soft/soft_backend.h"
#include "runtime/assets/primitives.h"
#include "runtime/backend/image.h"
#include "runtime/backend/rotation.h"
#include "runtime/math/transform.h"
#include "runtime/particles/scene_particles.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"
#include "tests/particles/particle_scenes.h"

namespace facet {
namespace {

constexpr std::int32_t width = 96, height = 64;

struct Mode {
  const char* name;
  soft::Visibility visibility;
  std::uint32_t band_lines;
  std::uint32_t threads;
};

constexpr Mode full{"full", soft::Visibility::full, 16, 1};
constexpr Mode modes[] = {
    full,
    {"band7", soft::Visibility::band, 7, 1},
    {"band16_t2", soft::Visibility::band, 16, 2},
    {"scanline", soft::Visibility::scanline, 1, 1},
    {"scanline4_t2", soft::Visibility::scanline, 4, 2},
};

// Orthographic, looking down -Z from z = 10: x in [-3, 3] and y in [-2, 2]
// fill the 96 x 64 target, 16 pixels a metre, world (0, 0) at pixel corner (48, 32).
CameraDesc ortho_camera() {
  CameraDesc c;
  c.view = math::look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
  c.projection = math::orthographic(-3, 3, -2, 2, 0.5f, 30.0f);
  return c;
}

// One particle at the emitter, still, living 100 s, born in the first step:
// a solid white additive billboard of half width `half`.
ParticleSystemDesc still_particle(float half, glm::vec4 color = {1, 1, 1, 1}) {
  ParticleSystemDesc d = test::one_particle(0.0f);
  d.emitter.size = {half, half};
  d.emitter.color = {color, color};
  d.render.sprite = ParticleSprite::solid;
  d.render.blend = ParticleBlend::additive;
  return d;
}

void add_emitter(Scene& scene, const ParticleSystemDesc& desc, glm::vec3 at) {
  SceneNode node;
  node.name = desc.label ? desc.label : "emitter";
  node.particle_emitter = static_cast<std::uint32_t>(scene.particle_emitters.size());
  node.translation = at;
  scene.particle_emitters.push_back(desc);
  scene.scenes[0].nodes.push_back(static_cast<std::uint32_t>(scene.nodes.size()));
  scene.nodes.push_back(node);
}

// An opaque unlit cube of half extent `half` at `at`, colour `color`.
void add_cube(Scene& scene, float half, glm::vec3 at, glm::vec4 color) {
  SceneMaterial material;
  material.base_color = color;
  material.unlit = true;
  scene.materials.push_back(material);
  ScenePrimitive primitive{cube(half), static_cast<std::uint32_t>(scene.materials.size() - 1), {}};
  primitive.bounds = {{-half, -half, -half}, {half, half, half}};
  scene.meshes.push_back({"cube", {primitive}, {}});
  SceneNode node;
  node.name = "cube";
  node.mesh = static_cast<std::uint32_t>(scene.meshes.size() - 1);
  node.translation = at;
  scene.scenes[0].nodes.push_back(static_cast<std::uint32_t>(scene.nodes.size()));
  scene.nodes.push_back(node);
}

Scene empty_scene() {
  Scene scene;
  scene.scenes.push_back({"main", {}});
  return scene;
}

// The scene with its particles at time t (each step posed by `pose`), one
// frame through the front end on a soft backend in `mode`, into a 96 x 64
// XRGB8888 image cleared to black.
Image render(Scene scene, Ticks t, const CameraDesc& camera, const Mode& mode = full,
             SceneParticles::PoseAt pose = nullptr) {
  Image image = *Image::create(width, height, PixelFormat::xrgb8888);
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  RotatedOutput output{image.surface(), Rotation::none, width, height};
  soft::SoftBackendDesc desc;
  desc.visibility = mode.visibility;
  desc.band_lines = mode.band_lines;
  desc.threads = mode.threads;
  desc.flush = soft::flush_to_output;
  desc.flush_user = &output;
  soft::SoftBackend backend(desc);
  Result<SceneParticles> particles = SceneParticles::create(scene, 0);
  EXPECT_TRUE(particles.ok()) << particles.error().message;
  if (!particles) return image;
  RenderFrontEnd front(backend);
  const Status uploaded = front.upload(scene, 0);
  EXPECT_TRUE(uploaded.ok()) << uploaded.message();
  const Status uploaded_particles = front.upload_particles(*particles);
  EXPECT_TRUE(uploaded_particles.ok()) << uploaded_particles.message();
  particles->advance_to(scene, t, pose);
  update_world_transforms(scene);
  RenderTarget target;
  target.color = mode.visibility == soft::Visibility::full ? image.surface()
                                                           : ColorSurface{nullptr, 0, width, height, image.format};
  FrameDesc frame;
  frame.camera = camera;
  frame.clear.color_value = {0, 0, 0, 0xFF};
  const Status rendered = front.render(target, frame);
  EXPECT_TRUE(rendered.ok()) << rendered.message();
  return image;
}

struct Rect {
  std::int32_t x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
  bool contains(std::int32_t x, std::int32_t y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// Every pixel inside `inside` is `in`, every other is `out` (rgb); the first
// few that are not, reported.
void expect_rect(const Image& image, const Rect& inside, Rgba8 in, Rgba8 out) {
  int wrong = 0;
  for (std::int32_t y = 0; y < image.height; ++y)
    for (std::int32_t x = 0; x < image.width; ++x) {
      const Rgba8 p = image.pixel(x, y);
      const Rgba8 want = inside.contains(x, y) ? in : out;
      if (p.r == want.r && p.g == want.g && p.b == want.b) continue;
      if (++wrong <= 8)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") is " << int(p.r) << " " << int(p.g) << " " << int(p.b)
                      << ", not " << int(want.r) << " " << int(want.g) << " " << int(want.b);
    }
  EXPECT_EQ(wrong, 0);
}

const Ticks one_second = ticks_per_second;
constexpr Rgba8 white{0xFF, 0xFF, 0xFF, 0xFF}, black{0, 0, 0, 0xFF};

// ---- (a) coverage -------------------------------------------------------------

// A billboard of half width 0.5 m at (0.5, -0.25): x in [0, 1] m and y in
// [-0.75, 0.25] m, which the orthographic camera puts at columns [48, 64) and
// rows [28, 44) (y down): pixel centres inside exactly those.
TEST(ParticleRender, SolidBillboardCoversItsOrthographicRectangle) {
  Scene scene = empty_scene();
  add_emitter(scene, still_particle(0.5f), {0.5f, -0.25f, 0});
  expect_rect(render(scene, one_second, ortho_camera()), {48, 28, 64, 44}, white, black);
}

// Perspective: yfov with tan(yfov / 2) = 1/2 and aspect 3/2, the particle 4 m
// ahead of the eye. Half width 0.5 m projects to 0.5 / (4 x 1/2) = 1/4 of the
// half height (8 rows of 32) and 1/4 / (3/2) of the half width (8 columns of
// 48): a 16 x 16 square round the centre, columns [40, 56), rows [24, 40).
TEST(ParticleRender, SolidBillboardCoversItsPerspectiveSquare) {
  Scene scene = empty_scene();
  add_emitter(scene, still_particle(0.5f), {0, 0, 0});
  CameraDesc camera;
  camera.view = math::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
  camera.projection = math::perspective(2.0f * 0.46364760900080611f, 1.5f, 0.1f, 50.0f);  // 2 atan(1/2)
  expect_rect(render(scene, one_second, camera), {40, 24, 56, 40}, white, black);
}

// Twice the size covers four times the pixels: the size is the half width.
TEST(ParticleRender, SizeIsTheHalfWidth) {
  Scene scene = empty_scene();
  add_emitter(scene, still_particle(1.0f), {0, 0, 0});
  expect_rect(render(scene, one_second, ortho_camera()), {32, 16, 64, 48}, white, black);
}

// ---- (b) visibility modes ---------------------------------------------------------

// An opaque cube, an alpha-blended system round it and an additive one
// through it, all overlapping on screen.
Scene busy_scene(std::uint64_t seed = 7) {
  Scene scene = empty_scene();
  add_cube(scene, 0.6f, {0, 0, 0}, {0.2f, 0.5f, 0.9f, 1.0f});
  ParticleSystemDesc alpha = test::busy_system(seed);
  alpha.label = "alpha";
  add_emitter(scene, alpha, {-0.4f, 0, 0});
  ParticleSystemDesc additive = test::busy_system(seed + 100);
  additive.label = "additive";
  additive.render.blend = ParticleBlend::additive;
  add_emitter(scene, additive, {0.4f, -0.2f, 0.2f});
  return scene;
}

CameraDesc busy_camera() {
  CameraDesc c;
  c.view = math::look_at({0.5f, 0.8f, 3.2f}, {0, 0.2f, 0}, {0, 1, 0});
  c.projection = math::perspective(1.0f, 1.5f, 0.1f, 30.0f);
  return c;
}

std::uint32_t differing_pixels(const Image& a, const Image& b) {
  std::uint32_t n = 0;
  for (std::int32_t y = 0; y < a.height; ++y)
    for (std::int32_t x = 0; x < a.width; ++x) {
      const Rgba8 p = a.pixel(x, y), q = b.pixel(x, y);
      n += p.r != q.r || p.g != q.g || p.b != q.b;
    }
  return n;
}

std::uint32_t lit_pixels(const Image& a) {
  std::uint32_t n = 0;
  for (std::int32_t y = 0; y < a.height; ++y)
    for (std::int32_t x = 0; x < a.width; ++x) {
      const Rgba8 p = a.pixel(x, y);
      n += p.r != 0 || p.g != 0 || p.b != 0;
    }
  return n;
}

TEST(ParticleRender, EveryVisibilityModeGivesTheSameBytes) {
  const Scene scene = busy_scene();
  const Ticks t = one_second + one_second / 4;
  const Image reference = render(scene, t, busy_camera());
  // The picture has particles in it: more than the cube alone.
  Scene cube_only = empty_scene();
  add_cube(cube_only, 0.6f, {0, 0, 0}, {0.2f, 0.5f, 0.9f, 1.0f});
  ASSERT_GT(differing_pixels(reference, render(cube_only, t, busy_camera())), 300u);
  for (const Mode& mode : modes) {
    SCOPED_TRACE(mode.name);
    const Image image = render(scene, t, busy_camera(), mode);
    EXPECT_EQ(image.pixels, reference.pixels) << differing_pixels(image, reference) << " pixels differ";
  }
}

// ---- (c) the same picture every time; the seed matters ------------------------------

TEST(ParticleRender, SameFrameTwiceSameBytes) {
  const Ticks t = one_second;
  EXPECT_EQ(render(busy_scene(), t, busy_camera()).pixels, render(busy_scene(), t, busy_camera()).pixels);
}

TEST(ParticleRender, AnotherSeedAnotherPicture) {
  const Ticks t = one_second;
  const Image a = render(busy_scene(7), t, busy_camera());
  const Image b = render(busy_scene(8), t, busy_camera());
  EXPECT_GT(differing_pixels(a, b), 100u);
}

// ---- (d) depth ------------------------------------------------------------------

// A red cube (x, y in [-1, 1] m: columns [32, 64), rows [16, 48)) between two
// white particles of half width 0.25 m: one behind it at (-0.5, 0, -3), hidden;
// one in front at (0.5, 0, 3), drawn over it. Each particle's square is
// 8 x 8 pixels round its centre.
TEST(ParticleRender, OpaqueSurfacesHideParticlesBehindThem) {
  Scene cube_only = empty_scene();
  add_cube(cube_only, 1.0f, {0, 0, 0}, {1, 0, 0, 1});
  const Image without = render(cube_only, one_second, ortho_camera());
  const Rgba8 red = without.pixel(48, 32);
  ASSERT_EQ(red.r, 0xFF);
  ASSERT_EQ(red.g, 0);
  expect_rect(without, {32, 16, 64, 48}, red, black);

  Scene scene = cube_only;
  add_emitter(scene, still_particle(0.25f), {-0.5f, 0, -3});
  add_emitter(scene, still_particle(0.25f), {0.5f, 0, 3});
  const Image with = render(scene, one_second, ortho_camera());
  const Rect behind{36, 28, 44, 36}, in_front{52, 28, 60, 36};
  for (std::int32_t y = 0; y < height; ++y)
    for (std::int32_t x = 0; x < width; ++x) {
      const Rgba8 p = with.pixel(x, y), q = without.pixel(x, y);
      if (in_front.contains(x, y)) {
        EXPECT_EQ(p.g, 0xFF) << "in front, pixel " << x << ", " << y;  // white added to red
        EXPECT_EQ(p.b, 0xFF) << "in front, pixel " << x << ", " << y;
      } else {
        EXPECT_TRUE(p.r == q.r && p.g == q.g && p.b == q.b) << "pixel " << x << ", " << y;  // behind: hidden
      }
    }
  (void)behind;
  // The hidden one is there: without the cube it is drawn.
  Scene no_cube = empty_scene();
  add_emitter(no_cube, still_particle(0.25f), {-0.5f, 0, -3});
  expect_rect(render(no_cube, one_second, ortho_camera()), behind, white, black);
}

// One additive system whose emitter is moved between its two bursts: the
// particle born first is 2 m nearer the camera and is drawn first (additive
// particles keep birth order). Were particles to write depth, the far one,
// drawn later, would fail the depth test where they overlap; they write none,
// so the overlap is the sum of the two.
void near_then_far(Scene& scene, Ticks t, void*) {
  scene.nodes[0].translation = {t < ticks_per_second / 4 ? 0.25f : -0.25f, 0, t < ticks_per_second / 4 ? 1.0f : -1.0f};
  scene.world_transforms_dirty = true;
  update_world_transforms(scene);
}

TEST(ParticleRender, ParticlesWriteNoDepth) {
  ParticleSystemDesc two = still_particle(0.5f, {0.2f, 0.2f, 0.2f, 1.0f});
  two.emitter.bursts = {{.time = 0.0f, .count = 1, .cycles = 2, .interval = 0.5f}};
  Scene scene = empty_scene();
  add_emitter(scene, two, {0.25f, 0, 1});
  // Before the second burst: the near one alone (columns [44, 60)), rows [24, 40).
  const Image first = render(scene, one_second / 4, ortho_camera(), full, near_then_far);
  const Rgba8 one = first.pixel(52, 32);
  ASSERT_GT(one.r, 0);
  ASSERT_LT(2 * one.r, 0xFF);
  expect_rect(first, {44, 24, 60, 40}, one, black);
  // Both: the far one at columns [36, 52); the overlap [44, 52) is the sum.
  const Image both = render(scene, one_second, ortho_camera(), full, near_then_far);
  const Rgba8 sum{std::uint8_t(2 * one.r), std::uint8_t(2 * one.g), std::uint8_t(2 * one.b), 0xFF};
  for (std::int32_t y = 0; y < height; ++y)
    for (std::int32_t x = 0; x < width; ++x) {
      const Rgba8 p = both.pixel(x, y);
      const bool near = x >= 44 && x < 60 && y >= 24 && y < 40, far = x >= 36 && x < 52 && y >= 24 && y < 40;
      const Rgba8 want = near && far ? sum : near || far ? one : black;
      EXPECT_TRUE(p.r == want.r && p.g == want.g && p.b == want.b)
          << "pixel (" << x << ", " << y << ") is " << int(p.r) << ", want " << int(want.r);
    }
  EXPECT_EQ(lit_pixels(both), 24u * 16u);
}

}  // namespace
}  // namespace facet
