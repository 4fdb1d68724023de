// Per-pixel lighting (pixel_lighting.h) and the specular power (specular_power.h)
// against hand-computed values: x^s from its tables, unit vectors from the integer
// 1/sqrt, each light type at one pixel (directional n.l, point with inverse square
// and the range window, spot inside, between and outside its cone), the Blinn-Phong
// highlight at its peak in the mirror direction and its falloff with shininess,
// the reversed normal of a back face, and agreement with the vertex stage at the
// same normal and position within 1/255. End to end: two-sided lighting in each
// shading (back faces lit like the front with the normal reversed, mirrored draws
// not reversed, nothing reversed when it is off), Phong against Gouraud on a flat
// quad, and the frame's shading override.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "backends/soft/pixel_lighting.h"
#include "backends/soft/soft_backend.h"
#include "backends/soft/specular_power.h"
#include "backends/soft/vertex_stage.h"
#include "light_test_util.h"

namespace facet::soft {
namespace {

using test::directional;
using test::point_light;
using test::set_of;

constexpr double q16 = 65536.0;

std::int64_t fixed16(double v) { return std::llround(v * q16); }

// One pixel of unlit colour `rgb` at view-space p with normal n (the camera's
// view is the identity, so view space is world space), lit per pixel; the
// result in [0, 1] per channel.
glm::vec3 pixel(const LightSet& lights, glm::vec3 p, glm::vec3 n, const MaterialDesc& material = {},
                glm::vec3 rgb = glm::vec3(1), bool back = false) {
  const DrawTransform t = prepare_draw(CameraDesc{}, glm::mat4(1.0f), material);
  const PixelLighting pl = prepare_pixel_lighting(prepare_lights(lights, glm::mat4(1.0f)), t, false, false);
  std::int64_t v[max_varyings] = {};
  for (int i = 0; i < 3; ++i) {
    v[varying_r + i] = fixed16(rgb[i] * 255.0);
    v[varying_nx + i] = fixed16(n[i]);
    v[varying_px + i] = fixed16(p[i]);
  }
  v[varying_a] = fixed16(255.0);
  light_pixel(pl, back, v);
  EXPECT_EQ(v[varying_a], fixed16(255.0)) << "alpha passes through";
  return glm::vec3(float(v[varying_r] / (255 * q16)), float(v[varying_g] / (255 * q16)),
                   float(v[varying_b] / (255 * q16)));
}

void expect_rgb(glm::vec3 got, glm::vec3 want, float tol = 2e-3f) {
  EXPECT_NEAR(got.r, want.r, tol);
  EXPECT_NEAR(got.g, want.g, tol);
  EXPECT_NEAR(got.b, want.b, tol);
}

TEST(SpecularPower, MatchesThePowerFunction) {
  EXPECT_EQ(specular_power(1 << 16, shininess_8_8(2048)), 1 << 16) << "1^s is 1 exactly";
  EXPECT_EQ(specular_power(0, shininess_8_8(1)), 0);
  EXPECT_EQ(specular_power(-5, shininess_8_8(8)), 0);
  EXPECT_NEAR(specular_power(1 << 15, shininess_8_8(2)), 16384, 1) << "0.5^2";
  EXPECT_NEAR(specular_power(1 << 15, shininess_8_8(1)), 32768, 1) << "0.5^1";
  for (const double s : {1.0, 2.5, 10.0, 30.0, 99.0, 256.0, 2048.0})
    for (const double x : {0.1, 0.5, 0.9, 0.99, 0.999}) {
      const double want = std::pow(double(fixed16(x)) / q16, double(shininess_8_8(float(s))) / 256.0);
      EXPECT_NEAR(specular_power(std::int32_t(fixed16(x)), shininess_8_8(float(s))) / q16, want, 2e-5) << x << "^" << s;
    }
}

TEST(SpecularPower, ShininessIsClampedToItsRange) {
  EXPECT_EQ(shininess_8_8(0.0f), 256u);
  EXPECT_EQ(shininess_8_8(std::nanf("")), 256u);
  EXPECT_EQ(shininess_8_8(30.5f), 30u * 256 + 128);
  EXPECT_EQ(shininess_8_8(1e9f), 2048u * 256);
}

TEST(PixelLighting, UnitVectorsAtEveryScale) {
  for (const std::int64_t scale : {1ll, 7ll, 1000ll, 65536ll, 1ll << 30}) {
    const IVec3 u = unit_vector({3 * scale, -4 * scale, 0});
    EXPECT_NEAR(double(u.x), 0.6 * q16, 2) << scale;
    EXPECT_NEAR(double(u.y), -0.8 * q16, 2) << scale;
    EXPECT_EQ(u.z, 0);
  }
  const IVec3 diagonal = unit_vector({100, 100, 100});
  EXPECT_NEAR(double(diagonal.x), q16 / std::sqrt(3.0), 2);
  const IVec3 zero = unit_vector({0, 0, 0});
  EXPECT_EQ(zero.x | zero.y | zero.z, 0);
}

TEST(PixelLighting, DirectionalIsAmbientPlusNDotL) {
  const LightSet lights =
      set_of({directional({0.6f, 0, 0.8f}, {1, 0.5f, 0.25f}), {LightType::ambient, {0.1f, 0.1f, 0.1f}, {}}});
  expect_rgb(pixel(lights, {0, 0, -1}, {0, 0, 1}), {0.9f, 0.5f, 0.3f});
  // The interpolated normal is renormalised: half length lights the same.
  expect_rgb(pixel(lights, {0, 0, -1}, {0, 0, 0.5f}), {0.9f, 0.5f, 0.3f});
  // The colour multiplies the light; facing away leaves the ambient.
  expect_rgb(pixel(lights, {0, 0, -1}, {0, 0, 1}, {}, {0.5f, 1, 1}), {0.45f, 0.5f, 0.3f});
  expect_rgb(pixel(lights, {0, 0, -1}, {0, 0, -1}), {0.1f, 0.1f, 0.1f});
}

TEST(PixelLighting, PointLightInverseSquareAndRangeWindow) {
  expect_rgb(pixel(set_of({point_light({0, 0, 2}, {0.8f, 0.4f, 2.0f})}), {0, 0, 0}, {0, 0, 1}), {0.2f, 0.1f, 0.5f});
  const glm::vec3 c(1.6f, 0.8f, 0.4f);
  // d = 2, range 4: (1 - (2/4)^4) / 2^2 = 15/64.
  expect_rgb(pixel(set_of({point_light({0, 0, 2}, c, 4.0f)}), {0, 0, 0}, {0, 0, 1}), c * (15.0f / 64.0f));
  expect_rgb(pixel(set_of({point_light({0, 0, 2}, c, 2.0f)}), {0, 0, 0}, {0, 0, 1}), {0, 0, 0});
  const float window = float(1.0 - std::pow(0.95, 4.0));
  expect_rgb(pixel(set_of({point_light({0, 0, 1.9f}, c, 2.0f)}), {0, 0, 0}, {0, 0, 1}), c * (window / (1.9f * 1.9f)));
  // Far away: 2500 / 50^2.
  expect_rgb(pixel(set_of({point_light({0, 0, 50}, glm::vec3(2500))}), {0, 0, 0}, {0, 0, 1}), glm::vec3(1));
  // Lambert: 60 degrees off the light halves it.
  expect_rgb(pixel(set_of({point_light({0, 0, 2}, {0.8f, 0.4f, 2.0f})}), {0, 0, 0}, {std::sqrt(3.0f) / 2, 0, 0.5f}),
             {0.1f, 0.05f, 0.25f});
}

TEST(PixelLighting, SpotInsideBetweenAndOutsideItsCone) {
  const double inner = std::cos(20.0 * M_PI / 180.0), outer = std::cos(30.0 * M_PI / 180.0);
  const glm::vec3 c(4.0f, 2.0f, 1.0f);
  LightDesc spot = point_light({0, 0, 2}, c);
  spot.type = LightType::spot;
  spot.direction = {0, 0, -1};
  spot.inner_cone_cos = float(inner);
  spot.outer_cone_cos = float(outer);
  const LightSet lights = set_of({spot});
  // At angle a from the axis on the plane z = 0: c cos^3 a / 4 times the cone's t^2.
  auto at_angle = [&](double cos_a) {
    const double x = 2.0 * std::sqrt(1.0 - cos_a * cos_a) / cos_a;
    return pixel(lights, {float(x), 0, 0}, {0, 0, 1});
  };
  auto point_part = [&](double cos_a) { return c * float(cos_a * cos_a * cos_a / 4.0); };
  expect_rgb(at_angle(1.0), c / 4.0f);
  const double cos15 = std::cos(15.0 * M_PI / 180.0);
  expect_rgb(at_angle(cos15), point_part(cos15));
  expect_rgb(at_angle(std::cos(35.0 * M_PI / 180.0)), {0, 0, 0});
  const double half = (inner + outer) / 2;
  expect_rgb(at_angle(half), point_part(half) * 0.25f);
}

MaterialDesc shiny(float shininess) {
  MaterialDesc m;
  m.specular = {1.0f, 0.5f, 0.25f};
  m.shininess = shininess;
  return m;
}

TEST(PixelLighting, HighlightPeaksInTheMirrorDirectionAndNarrowsWithShininess) {
  const glm::vec3 black(0);  // no diffuse colour: the highlight alone
  const glm::vec3 ks(1.0f, 0.5f, 0.25f);
  // The viewer 45 degrees off the normal (towards +x); the light mirrored, 45 degrees towards -x.
  const glm::vec3 p(-1, 0, -1);
  const float r = std::sqrt(0.5f);
  expect_rgb(pixel(set_of({directional({-r, 0, r}, glm::vec3(1))}), p, {0, 0, 1}, shiny(32), black), ks);
  // Viewer on the normal, light 60 degrees off: h is 30 degrees off, (cos 30)^s.
  const glm::vec3 l(std::sqrt(3.0f) / 2, 0, 0.5f);
  for (const float s : {8.0f, 64.0f}) {
    const float want = float(std::pow(std::cos(M_PI / 6), double(s)));
    expect_rgb(pixel(set_of({directional(l, glm::vec3(1))}), {0, 0, -2}, {0, 0, 1}, shiny(s), black), ks * want);
  }
  // A light behind the surface (n.l < 0) gives no highlight though n.h > 0; ambient none at all.
  const glm::vec3 behind = glm::normalize(glm::vec3(1, 0, -0.05f));
  expect_rgb(pixel(set_of({directional(behind, glm::vec3(1))}), {0, 0, -2}, {0, 0, 1}, shiny(1), black), black);
  expect_rgb(pixel(set_of({{LightType::ambient, glm::vec3(1), {}}}), {0, 0, -2}, {0, 0, 1}, shiny(1), black), black);
  // A point light at the viewer, 2 away: colour 4 / 4, at the peak.
  expect_rgb(pixel(set_of({point_light({0, 0, 0}, glm::vec3(4))}), {0, 0, -2}, {0, 0, 1}, shiny(16), black), ks);
}

TEST(PixelLighting, EmissiveAddsAndABackFaceReversesTheNormal) {
  MaterialDesc m;
  m.emissive = {0.25f, 0, 0};
  const LightSet lights = set_of({directional({0, 0, 1}, glm::vec3(0.5f))});
  expect_rgb(pixel(lights, {0, 0, -1}, {0, 0, 1}, m), {0.75f, 0.5f, 0.5f});
  expect_rgb(pixel(lights, {0, 0, -1}, {0, 0, -1}, m), {0.25f, 0, 0});
  expect_rgb(pixel(lights, {0, 0, -1}, {0, 0, -1}, m, glm::vec3(1), true), {0.75f, 0.5f, 0.5f});
}

// The same model per vertex (vertex_stage.cpp, in real) and per pixel (integers)
// at one normal and position: within 1/255 on every channel.
TEST(PixelLighting, AgreesWithTheVertexStageWithinOneLevel) {
  LightDesc spot = point_light({1, 2, 1}, {3, 2, 1}, 10.0f);
  spot.type = LightType::spot;
  spot.direction = glm::normalize(glm::vec3(-0.3f, -1, -1));
  spot.inner_cone_cos = 0.95f;
  spot.outer_cone_cos = 0.7f;
  const LightSet lights = set_of({{LightType::ambient, {0.1f, 0.05f, 0.1f}, {}},
                                  directional(glm::normalize(glm::vec3(0.3f, 0.5f, 1)), {0.6f, 0.5f, 0.4f}),
                                  point_light({-1, 0.5f, 0.5f}, {1, 1.5f, 2}),
                                  spot});
  MaterialDesc m = shiny(24);
  m.base_color = {0.9f, 0.7f, 0.5f, 1};
  m.emissive = {0.02f, 0, 0.05f};
  const DrawTransform t = prepare_draw(CameraDesc{}, glm::mat4(1.0f), m);
  const FrameLights frame = prepare_lights(lights, glm::mat4(1.0f));
  const rvec4 white(real(1), real(1), real(1), real(1));
  const glm::vec3 points[] = {{0, 0, -1}, {0.3f, -0.2f, -2}, {-0.5f, 0.4f, -0.5f}, {0.8f, 0.9f, -3}};
  const glm::vec3 normals[] = {{0, 0, 1}, {0.3f, 0.2f, 0.9f}, {-0.6f, 0.1f, 0.7f}, {0.1f, -0.4f, 0.8f}};
  for (const glm::vec3& p : points)
    for (const glm::vec3& n0 : normals) {
      const glm::vec3 n = glm::normalize(n0);
      const glm::vec4 vertex = to_float(light_color(t, frame, to_real(p), to_real(n), white));
      const glm::vec3 c(m.base_color);
      expect_rgb(pixel(lights, p, n, m, c), glm::vec3(vertex), 1.0f / 255);
    }
}

// ---- end to end --------------------------------------------------------------------

struct QuadScene {
  Shading shading = Shading::gouraud;
  bool two_sided = false;
  bool back = false;      // wound clockwise on screen, normals away from the camera
  bool mirrored = false;  // drawn through a mirroring model matrix (x -> -x)
  bool directional = true;
  glm::vec3 specular = glm::vec3(0);
  ShadingOverride shading_override = ShadingOverride::none;
  LightSet lights;  // empty: ambient 0.1 plus (directional) 0.8 towards (0.6, 0, 0.8)
};

// A 1 x 1 quad at z = -1 (orthographic identity camera) drawn into 16 x 16, XRGB8888.
std::vector<std::uint32_t> render_quad(const QuadScene& q) {
  SoftBackend backend;
  const float positions[] = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1};
  const float nz = q.back ? -1.0f : 1.0f;
  const float normals[] = {0, 0, nz, 0, 0, nz, 0, 0, nz, 0, 0, nz};
  const std::uint16_t front[] = {0, 1, 2, 0, 2, 3};
  const std::uint16_t back[] = {0, 2, 1, 0, 3, 2};
  MeshDesc md;
  md.positions = positions;
  md.normals = normals;
  md.vertex_count = 4;
  md.indices16 = q.back ? back : front;
  md.index_count = 6;
  const MeshHandle quad = *backend.create_mesh(md);
  MaterialDesc material;
  material.depth_test = false;
  material.cull = CullMode::none;
  material.shading = q.shading;
  material.two_sided_lighting = q.two_sided;
  material.specular = q.specular;
  material.base_color = {0.9f, 0.8f, 0.7f, 1};
  const MaterialHandle mat = *backend.create_material(material);
  std::vector<std::uint32_t> pixels(16 * 16, 0);
  RenderTarget target;
  target.color = {pixels.data(), 16 * 4, 16, 16, PixelFormat::xrgb8888};
  FrameDesc frame;
  frame.shading_override = q.shading_override;
  frame.lights = q.lights;
  if (frame.lights.count == 0) {
    frame.lights = set_of({{LightType::ambient, glm::vec3(0.1f), {}}});
    if (q.directional) frame.lights.lights[frame.lights.count++] = directional({0.6f, 0, 0.8f}, glm::vec3(0.8f));
  }
  EXPECT_TRUE(backend.begin_frame(target, frame).ok());
  DrawDesc draw;
  draw.mesh = quad;
  draw.material = mat;
  draw.mirrored = q.mirrored;
  if (q.mirrored) draw.model = glm::mat4(glm::mat3(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)));
  backend.draw(draw);
  EXPECT_TRUE(backend.end_frame().ok());
  return pixels;
}

int channel(std::uint32_t p, int shift) { return int((p >> shift) & 0xFF); }

// Every pixel of a and b within `levels` per channel.
void expect_images_near(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b, int levels) {
  ASSERT_EQ(a.size(), b.size());
  int worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const int shift : {0, 8, 16}) worst = std::max(worst, std::abs(channel(a[i], shift) - channel(b[i], shift)));
  EXPECT_LE(worst, levels);
}

void expect_back_lit_like_front(Shading shading) {
  QuadScene q;
  q.shading = shading;
  const std::vector<std::uint32_t> lit_front = render_quad(q);
  q.directional = false;
  const std::vector<std::uint32_t> ambient_only = render_quad(q);
  q.directional = true;
  ASSERT_NE(lit_front[8 * 16 + 8], ambient_only[8 * 16 + 8]) << "the light shows";
  q.back = true;
  EXPECT_EQ(render_quad(q), ambient_only) << "one-sided: the back faces away from the light";
  q.two_sided = true;
  EXPECT_EQ(render_quad(q), lit_front) << "two-sided";
  // A mirrored draw's clockwise front is a front: not reversed.
  q.back = false;
  q.mirrored = true;
  EXPECT_EQ(render_quad(q), lit_front) << "mirrored";
}

TEST(TwoSidedLighting, GouraudBackFacesAreLitWithTheNormalReversed) { expect_back_lit_like_front(Shading::gouraud); }
TEST(TwoSidedLighting, FlatBackFacesAreLitWithTheFaceNormalReversed) { expect_back_lit_like_front(Shading::flat); }
TEST(TwoSidedLighting, PhongBackFacesAreLitWithTheNormalReversed) { expect_back_lit_like_front(Shading::phong); }

TEST(PerPixelLighting, AFlatQuadUnderADirectionalLightMatchesGouraud) {
  // Diffuse only: n.l is the same at every pixel of a flat quad, so per pixel and
  // per vertex must agree (a highlight would not: the direction to the viewer,
  // and with it the half vector, changes across the quad).
  QuadScene q;
  const std::vector<std::uint32_t> gouraud = render_quad(q);
  q.shading = Shading::phong;
  const std::vector<std::uint32_t> phong = render_quad(q);
  EXPECT_NE(gouraud[8 * 16 + 8], 0u);
  // 1/255 of linear light, after sRGB encoding at these levels: at most one step.
  expect_images_near(gouraud, phong, 1);
}

TEST(PerPixelLighting, APointLightIsEvaluatedAtEachPixel) {
  // A light 0.5 in front of the quad's centre: per vertex the corners (d = 1.5)
  // are interpolated, per pixel the centre (d = 0.5) is nine times brighter.
  QuadScene q;
  q.lights = set_of({point_light({0, 0, -0.5f}, glm::vec3(0.05f))});
  const std::vector<std::uint32_t> gouraud = render_quad(q);
  q.shading = Shading::phong;
  const std::vector<std::uint32_t> phong = render_quad(q);
  const std::uint32_t centre = 8 * 16 + 8;
  EXPECT_GT(channel(phong[centre], 16), channel(gouraud[centre], 16) + 20);
  EXPECT_GT(channel(phong[centre], 16), channel(phong[0], 16)) << "brightest under the light";
}

TEST(PerPixelLighting, TheFrameOverridesEachMaterialsShadingButNotFlat) {
  QuadScene q;
  q.lights = set_of({point_light({0, 0, -0.5f}, glm::vec3(0.05f))});
  const std::vector<std::uint32_t> gouraud = render_quad(q);
  q.shading = Shading::phong;
  const std::vector<std::uint32_t> phong = render_quad(q);
  q.shading = Shading::flat;
  const std::vector<std::uint32_t> flat = render_quad(q);
  ASSERT_NE(gouraud, phong);
  q.shading_override = ShadingOverride::phong;
  EXPECT_EQ(render_quad(q), flat) << "flat stays flat";
  q.shading = Shading::gouraud;
  EXPECT_EQ(render_quad(q), phong);
  q.shading = Shading::phong;
  q.shading_override = ShadingOverride::gouraud;
  EXPECT_EQ(render_quad(q), gouraud);
  q.shading_override = ShadingOverride::none;
  EXPECT_EQ(render_quad(q), phong);
}

}  // namespace
}  // namespace facet::soft
