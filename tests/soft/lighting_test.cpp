// Vertex lighting of the software backend against hand-computed values: each
// light type at a vertex (point at distance 2 gives a quarter, the range window
// and its cut-off, a spot inside, outside and halfway through its cone), lights
// adding up, emissive adding and saturating, lights and vertices placed through
// the view and model matrices, a sweep of distances 0.1 to 100 that holds both
// builds (float and Q16.16) to the exact value, and one lit quad drawn end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "backends/soft/snap.h"
#include "backends/soft/soft_backend.h"
#include "backends/soft/vertex_stage.h"
#include "light_test_util.h"
#include "runtime/math/real.h"
#include "tests/support/srgb.h"

namespace facet::soft {
namespace {

using test::point_light;
using test::set_of;
using test::spot_light;

// Both builds stay this close to the exact value on every [0, 1] channel (the
// float build is far closer; the bound is Q16.16's, vertex_stage.h).
constexpr float tolerance = 5e-4f;

// The lit colour of a white vertex at `position` with normal `normal` (object
// space), for a camera at the origin looking down -Z unless `view` says otherwise.
glm::vec4 lit(const LightSet& lights, glm::vec3 position, glm::vec3 normal, const MaterialDesc& material = {},
              const glm::mat4& view = glm::mat4(1.0f), const glm::mat4& model = glm::mat4(1.0f)) {
  CameraDesc camera;
  camera.view = view;
  const DrawTransform t = prepare_draw(camera, model, material);
  const FrameLights frame = prepare_lights(lights, view);
  const rvec4 white(real(1), real(1), real(1), real(1));
  return to_float(light_color(t, frame, to_real(position), to_real(normal), white));
}

void expect_rgb(const glm::vec4& got, glm::vec3 want, float tol = tolerance) {
  EXPECT_NEAR(got.r, want.r, tol);
  EXPECT_NEAR(got.g, want.g, tol);
  EXPECT_NEAR(got.b, want.b, tol);
  EXPECT_EQ(got.a, 1.0f);
}

TEST(Lighting, PointLightAtDistanceTwoGivesAQuarter) {
  const LightSet lights = set_of({point_light({0, 0, 2}, {0.8f, 0.4f, 2.0f})});
  expect_rgb(lit(lights, {0, 0, 0}, {0, 0, 1}), {0.2f, 0.1f, 0.5f});
  // Lambert: the normal 60 degrees off the light halves it.
  const glm::vec3 tilted(std::sqrt(3.0f) / 2, 0, 0.5f);
  expect_rgb(lit(lights, {0, 0, 0}, tilted), {0.1f, 0.05f, 0.25f});
  // Facing away: nothing.
  expect_rgb(lit(lights, {0, 0, 0}, {0, 0, -1}), {0, 0, 0});
}

TEST(Lighting, RangeWindowAndCutOff) {
  const glm::vec3 c(1.6f, 0.8f, 0.4f);
  // d = 2, range 4: (1 - (2/4)^4) / 2^2 = 15/64.
  expect_rgb(lit(set_of({point_light({0, 0, 2}, c, 4.0f)}), {0, 0, 0}, {0, 0, 1}), c * (15.0f / 64.0f));
  // d = range and beyond: cut off.
  expect_rgb(lit(set_of({point_light({0, 0, 2}, c, 2.0f)}), {0, 0, 0}, {0, 0, 1}), {0, 0, 0});
  expect_rgb(lit(set_of({point_light({0, 0, 2}, c, 1.5f)}), {0, 0, 0}, {0, 0, 1}), {0, 0, 0});
  // Just inside: d = 1.9, range 2 gives (1 - 0.95^4) / 1.9^2.
  const double window = 1.0 - std::pow(0.95, 4.0);
  expect_rgb(lit(set_of({point_light({0, 0, 1.9f}, c, 2.0f)}), {0, 0, 0}, {0, 0, 1}), c * float(window / (1.9 * 1.9)));
  // Range 0 (and a negative one) is infinite: plain inverse square far away.
  expect_rgb(lit(set_of({point_light({0, 0, 50}, glm::vec3(2500.0f), 0.0f)}), {0, 0, 0}, {0, 0, 1}), glm::vec3(1));
  expect_rgb(lit(set_of({point_light({0, 0, 50}, glm::vec3(1250.0f), -1.0f)}), {0, 0, 0}, {0, 0, 1}), glm::vec3(0.5f));
}

TEST(Lighting, SpotConeInsideOutsideAndHalfway) {
  // A spot 2 above the origin shining down -Z; cones of 20 and 30 degrees.
  const double inner = std::cos(20.0 * M_PI / 180.0), outer = std::cos(30.0 * M_PI / 180.0);
  const glm::vec3 c(4.0f, 2.0f, 1.0f);
  const LightSet lights = set_of({spot_light({0, 0, 2}, {0, 0, -1}, c, float(inner), float(outer))});
  // Under the light, inside the inner cone: the full point light, c / 4.
  expect_rgb(lit(lights, {0, 0, 0}, {0, 0, 1}), c / 4.0f);
  // A vertex at angle a from the axis, on the plane z = 0, normal +Z: distance
  // 2 / cos a and Lambert cos a, so the point light gives c cos^3 a / 4.
  auto at_angle = [&](double cos_a) {
    const double x = 2.0 * std::sqrt(1.0 - cos_a * cos_a) / cos_a;
    return lit(lights, {float(x), 0, 0}, {0, 0, 1});
  };
  auto point_part = [&](double cos_a) { return c * float(cos_a * cos_a * cos_a / 4.0); };
  // 15 degrees: inside the inner cone, full.
  const double cos15 = std::cos(15.0 * M_PI / 180.0);
  expect_rgb(at_angle(cos15), point_part(cos15));
  // 35 degrees: outside the outer cone, none.
  expect_rgb(at_angle(std::cos(35.0 * M_PI / 180.0)), {0, 0, 0});
  // Halfway between the cosines: t = 1/2, so a quarter (glTF's t * t).
  const double half = (inner + outer) / 2;
  expect_rgb(at_angle(half), point_part(half) * 0.25f);
  // A quarter of the way from outer: t = 1/4, a sixteenth.
  const double quarter = outer + (inner - outer) / 4;
  expect_rgb(at_angle(quarter), point_part(quarter) * (1.0f / 16.0f));
}

TEST(Lighting, SpotWithEqualConesHasAnEdgeOneThousandthWide) {
  const LightSet lights = set_of({spot_light({0, 0, 2}, {0, 0, -1}, {4, 4, 4}, 0.9f, 0.9f)});
  expect_rgb(lit(lights, {0, 0, 0}, {0, 0, 1}), glm::vec3(1));
  // cos a = 0.8995: t = (0.8995 - 0.9) / 0.001 < 0, none; 0.9005: t = 0.5, a quarter.
  for (const double cos_a : {0.8995, 0.9005}) {
    const double x = 2.0 * std::sqrt(1.0 - cos_a * cos_a) / cos_a;
    const double t = std::clamp((cos_a - 0.9) / 0.001, 0.0, 1.0);
    const double want = 4.0 * cos_a * cos_a * cos_a / 4.0 * t * t;
    // The cone's factor amplifies the cosine's error 1000 times here.
    expect_rgb(lit(lights, {float(x), 0, 0}, {0, 0, 1}), glm::vec3(float(want)), real_is_fixed ? 0.05f : 1e-3f);
  }
}

TEST(Lighting, LightsAddUpAndClamp) {
  const LightDesc ambient{LightType::ambient, {0.1f, 0.2f, 0.05f}, {}};
  const LightDesc sun{LightType::directional, {0.3f, 0.1f, 0.2f}, {0, 0, -1}};
  const LightDesc bulb = point_light({0, 0, 2}, {0.4f, 0.8f, 1.2f});                          // a quarter: .1 .2 .3
  const LightDesc spot = spot_light({0, 0, 4}, {0, 0, -1}, {1.6f, 0.8f, 3.2f}, 0.95f, 0.9f);  // 1/16: .1 .05 .2
  expect_rgb(lit(set_of({ambient, sun, bulb, spot}), {0, 0, 0}, {0, 0, 1}), {0.6f, 0.55f, 0.75f});
  // Eight point lights at once, each 1/8 of full strength at d = 2: white.
  LightSet eight;
  for (std::uint32_t i = 0; i < max_lights; ++i) eight.lights[eight.count++] = point_light({0, 0, 2}, glm::vec3(0.5f));
  expect_rgb(lit(eight, {0, 0, 0}, {0, 0, 1}), glm::vec3(1));
  // Far too much light saturates at 1, and a light at the vertex itself lights nothing.
  expect_rgb(lit(set_of({point_light({0, 0, 0.01f}, glm::vec3(1000))}), {0, 0, 0}, {0, 0, 1}), glm::vec3(1));
  expect_rgb(lit(set_of({point_light({0, 0, 0}, glm::vec3(1))}), {0, 0, 0}, {0, 0, 1}), glm::vec3(0));
}

TEST(Lighting, NearerThanTheMinimumDistanceLightsAsAtIt) {
  // d = 1/32 lights as d = 1/16: colour x 256.
  const glm::vec3 c(1.0f / 512, 1.0f / 1024, 1.0f / 256);
  expect_rgb(lit(set_of({point_light({0, 0, 1.0f / 32}, c)}), {0, 0, 0}, {0, 0, 1}), {0.5f, 0.25f, 1.0f});
}

TEST(Lighting, EmissiveAddsAfterLightingAndSaturates) {
  MaterialDesc m;
  m.base_color = {0.5f, 0.5f, 0.5f, 1};
  m.emissive = {0.3f, 0.95f, 0};
  const LightSet ambient = set_of({{LightType::ambient, {0.2f, 0.2f, 0.2f}, {}}});
  // 0.5 x 0.2 = 0.1, plus emissive: 0.4, 1.05 clamped to 1, 0.1.
  expect_rgb(lit(ambient, {0, 0, 0}, {0, 0, 1}, m), {0.4f, 1.0f, 0.1f});
  // No light at all: emissive alone.
  expect_rgb(lit(LightSet{}, {0, 0, 0}, {0, 0, 1}, m), {0.3f, 0.95f, 0});
  // Unlit materials ignore it.
  m.unlit = true;
  expect_rgb(lit(ambient, {0, 0, 0}, {0, 0, 1}, m), {0.5f, 0.5f, 0.5f});
}

// Blinn-Phong per vertex: the viewer at the view-space origin, h halfway
// between it and the light; GL's single colour, so it adds to the lit colour.
TEST(Lighting, SpecularPerVertexIsTheBlinnPhongHighlight) {
  MaterialDesc m;
  m.base_color = {0.5f, 0.5f, 0.5f, 1};
  m.specular = {1.0f, 0.5f, 0.0f};
  m.shininess = 16;
  // Light 60 degrees off the normal, viewer on it (vertex at z = -2): n.l = 1/2,
  // h 30 degrees off, so 0.5 x 0.5 + specular x (cos 30)^16.
  const LightDesc sun{LightType::directional, glm::vec3(1), -glm::vec3(std::sqrt(3.0f) / 2, 0, 0.5f)};
  const float highlight = float(std::pow(std::cos(M_PI / 6), 16.0));
  expect_rgb(lit(set_of({sun}), {0, 0, -2}, {0, 0, 1}, m), {0.25f + highlight, 0.25f + highlight / 2, 0.25f});
  // At the mirror direction (the light on the viewer's axis) the highlight is full.
  const LightDesc head{LightType::directional, glm::vec3(0.5f), {0, 0, -1}};
  expect_rgb(lit(set_of({head}), {0, 0, -2}, {0, 0, 1}, m), {0.75f, 0.5f, 0.25f});
  // A point light at the viewer, 2 away: 2 / 4 reaches, diffuse and highlight alike.
  expect_rgb(lit(set_of({point_light({0, 0, 0}, glm::vec3(2))}), {0, 0, -2}, {0, 0, 1}, m), {0.75f, 0.5f, 0.25f});
  // Light from behind: no diffuse and no highlight; ambient: no highlight.
  const LightDesc behind{LightType::directional, glm::vec3(1), glm::normalize(glm::vec3(-1, 0, 0.05f))};
  expect_rgb(lit(set_of({behind}), {0, 0, -2}, {0, 0, 1}, m), {0, 0, 0});
  expect_rgb(lit(set_of({{LightType::ambient, glm::vec3(0.5f), {}}}), {0, 0, -2}, {0, 0, 1}, m), {0.25f, 0.25f, 0.25f});
  // Specular 0 (the default) is exactly the diffuse colour.
  m.specular = glm::vec3(0);
  expect_rgb(lit(set_of({head}), {0, 0, -2}, {0, 0, 1}, m), {0.25f, 0.25f, 0.25f});
}

// A colour as the rasterizer reads it: snapped (where the sign of a zero or a NaN,
// which lighting a side in a different order may change, no longer shows).
ScreenVertex snapped(const rvec4& c) {
  ScreenVertex s;
  snap_colors(c, s);
  return s;
}

void expect_same_snapped(const rvec4& got, const rvec4& want) {
  const ScreenVertex a = snapped(got), b = snapped(want);
  for (int i = varying_r; i <= varying_a; ++i) EXPECT_EQ(a.varyings[i], b.varyings[i]) << "channel " << i;
}

// Two-sided Gouraud lights both sides of a vertex in one pass: each colour must be
// the one light_color gives that side on its own, bit for bit once snapped, for
// every kind of light, a highlight, a scaled and turned model, and normals of any
// length: zero, tiny, and (Q16.16) at the ends of the range, where negating or
// transforming one saturates.
TEST(Lighting, TwoSidedLightsEachSideAsOnItsOwn) {
  const LightSet lights = set_of({test::directional({0.3f, 0.8f, 0.5f}, {0.7f, 0.6f, 0.5f}),
                                  point_light({1, 2, 2}, {0.8f, 0.4f, 2.0f}, 10.0f),
                                  spot_light({0, 3, 1}, {0, -1, -0.2f}, {2, 2, 2}, 0.95f, 0.8f),
                                  {LightType::ambient, glm::vec3(0.1f), {}}});
  MaterialDesc m;
  m.base_color = {0.9f, 0.7f, 0.5f, 0.8f};
  m.specular = {0.5f, 0.5f, 0.5f};
  m.shininess = 20;
  m.emissive = {0.05f, 0.0f, 0.1f};
  CameraDesc camera;
  camera.view = glm::lookAt(glm::vec3(1, 2, 6), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 model = glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 1, 1)), glm::vec3(3, 1, 0.5f));
  const DrawTransform t = prepare_draw(camera, model, m);
  const FrameLights frame = prepare_lights(lights, camera.view);
  const float big = 32768.0f;  // saturates to Q16.16's largest value; its negation is the smallest
  const glm::vec3 normals[] = {{0, 0, 1},   {0.3f, -0.9f, 0.1f}, {-1, -1, -1},    {2e-5f, 0, 0},   {0, 0, 0},
                               {big, 0, 0}, {-big, 1, 0},        {0, -big, -big}, {1000, -3000, 2}};
  const rvec4 color(real(1), real(0.5f), real(0.25f), real(1));
  for (const glm::vec3& n : normals) {
    const rvec3 normal = to_real(n);
    for (const glm::vec3& p : {glm::vec3(0.5f, -0.2f, 0.3f), glm::vec3(0, 2.5f, 0.5f)}) {
      SCOPED_TRACE(testing::Message() << "normal " << n.x << " " << n.y << " " << n.z << ", position " << p.x);
      const TwoSidedColor both = light_two_sided(t, frame, to_real(p), normal, unlit_color(t, color));
      expect_same_snapped(both.front, light_color(t, frame, to_real(p), normal, color));
      expect_same_snapped(both.back, light_color(t, frame, to_real(p), -normal, color));
    }
  }
}

TEST(Lighting, LightsAndVerticesArePlacedByTheViewAndModel) {
  // World: a vertex at (10, 0, -5) facing +X, a point light 2 along +X of it, a
  // spot 2 above it shining down. Camera and model move it around; the answer stays.
  const LightSet lights = set_of({point_light({12, 0, -5}, {0.4f, 0.4f, 0.4f}),
                                  spot_light({10, 2, -5}, {0, -1, 0}, {0.8f, 0.8f, 0.8f}, 0.99f, 0.9f)});
  const float expect_x = 0.1f;  // the point light: 0.4 / 4, Lambert 1; the spot grazes (Lambert 0)
  glm::mat4 model(1.0f);
  model[3] = glm::vec4(10, 0, -5, 1);
  glm::mat4 view(1.0f);
  view[3] = glm::vec4(-3, 1, -20, 1);  // camera at (3, -1, 20)
  expect_rgb(lit(lights, {0, 0, 0}, {1, 0, 0}, {}, view, model), glm::vec3(expect_x));
  // Facing up instead: the spot, 0.8 / 4, and the point light grazes.
  const glm::mat4 turned = glm::mat4(glm::mat3(glm::vec3(0, 0, -1), glm::vec3(0, 1, 0), glm::vec3(1, 0, 0))) * view;
  expect_rgb(lit(lights, {0, 0, 0}, {0, 1, 0}, {}, turned, model), glm::vec3(0.2f));
}

// Both builds against the exact value, d from 0.1 to 100, with the light's colour
// chosen so that the result is mid-range (where Q16.16 must not lose bits to
// 1 / d^2), full, and small. The fixed-point bound, 1e-3, is set near d = 0.1 by
// the colour's own Q16.16 step: half of 2^-16, divided by d^2, is 7.6e-4 there.
// The float build is exact to rounding, so the two builds agree within 1e-3.
TEST(Lighting, DistanceSweepMatchesTheExactValueInBothBuilds) {
  double worst = 0;
  for (int step = 0; step <= 60; ++step) {
    const double d = 0.1 * std::pow(1000.0, step / 60.0);
    for (const double target : {0.7, 1.0, 0.01}) {
      const double color = target * d * d;
      const double range = 2.5 * d;
      const double window = 1.0 - std::pow(d / range, 4.0);
      const glm::vec4 got =
          lit(set_of({point_light({0, 0, float(d)}, glm::vec3(float(color)), float(range))}), {0, 0, 0}, {0, 0, 1});
      worst = std::max(worst, std::abs(double(got.r) - target * window));
    }
  }
  EXPECT_LT(worst, real_is_fixed ? 1e-3 : 1e-5) << "worst error " << worst;
}

TEST(Lighting, LitQuadDrawnEndToEnd) {
  // A quad at z = -1, the camera at the origin (orthographic identity), a point
  // light at (0, 0, 1): every corner is sqrt(4.5) away at Lambert 2 / sqrt(4.5).
  SoftBackend backend;
  const float positions[] = {-0.5f, -0.5f, -1, 0.5f, -0.5f, -1, 0.5f, 0.5f, -1, -0.5f, 0.5f, -1};
  const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const std::uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  MeshDesc md;
  md.positions = positions;
  md.normals = normals;
  md.vertex_count = 4;
  md.indices16 = indices;
  md.index_count = 6;
  const MeshHandle quad = *backend.create_mesh(md);
  MaterialDesc material;
  material.depth_test = false;
  material.emissive = {0, 0, 0.25f};
  const MaterialHandle mat = *backend.create_material(material);

  std::vector<std::uint32_t> pixels(8 * 8, 0);
  RenderTarget target;
  target.color = {pixels.data(), 8 * 4, 8, 8, PixelFormat::xrgb8888};
  FrameDesc frame;
  frame.lights = set_of({point_light({0, 0, 1}, {2.25f, 1.125f, 0.0f})});
  ASSERT_TRUE(backend.begin_frame(target, frame).ok());
  DrawDesc draw;
  draw.mesh = quad;
  draw.material = mat;
  backend.draw(draw);
  ASSERT_TRUE(backend.end_frame().ok());

  const double falloff = (2.0 / std::sqrt(4.5)) / 4.5;  // Lambert / d^2
  // The stored value of linear v: the pipeline encodes the lit colour to sRGB.
  const auto level = [](double v) { return int(std::lround(test::stored_level(std::min(v, 1.0) * 255.0))); };
  const std::uint32_t centre = pixels[4 * 8 + 4];
  EXPECT_NEAR(int((centre >> 16) & 0xFF), level(2.25 * falloff), 1);
  EXPECT_NEAR(int((centre >> 8) & 0xFF), level(1.125 * falloff), 1);
  EXPECT_NEAR(int(centre & 0xFF), level(0.25), 1);
  EXPECT_EQ(pixels[0] & 0xFFFFFFu, 0u) << "outside the quad: the clear colour";
}

}  // namespace
}  // namespace facet::soft
