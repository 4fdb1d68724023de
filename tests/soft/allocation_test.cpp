// After the first frame, rendering allocates nothing: a counting global operator
// new watches frames 2..N of a scene that clips, culls, tests depth and dithers,
// lit by ambient, directional, point and spot lights on an emissive material,
// with lines (clipped by the near plane) and textured points beside the triangles,
// a quad sampled trilinearly from a mipmapped LA88 texture, and the quad again
// alpha-blended and additively blended over it (reading the target back), with
// the lines redrawn alpha-tested, and a closed sphere drawn double-sided (its
// back faces after its front faces, against a coarse depth buffer).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "backends/soft/soft_backend.h"
#include "tests/support/counting_allocator.h"

namespace facet {
namespace {

glm::mat4 frustum(float n, float f) {
  glm::mat4 m(0.0f);
  m[0][0] = m[1][1] = 1.0f;  // 90 degrees, square
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1;
  m[3][2] = -2 * f * n / (f - n);
  return m;
}

TEST(Allocation, FramesAfterTheFirstAllocateNothing) {
  soft::SoftBackend backend;
  // A ground plane through the near plane (clipping), and a fan of lit triangles.
  const float e = 50.0f;
  const float ground[] = {-e, -1, e, e, -1, e, e, -1, -e, -e, -1, e, e, -1, -e, -e, -1, -e};
  const float normals[] = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  MeshDesc md;
  md.positions = ground;
  md.normals = normals;
  md.vertex_count = 6;
  const MeshHandle plane = *backend.create_mesh(md);
  MaterialDesc lit;
  lit.cull = CullMode::none;
  lit.emissive = {0.05f, 0.1f, 0};
  const MaterialHandle gouraud = *backend.create_material(lit);
  lit.shading = Shading::flat;
  const MaterialHandle flat = *backend.create_material(lit);

  // Lines on the ground from behind the eye to beyond the far plane, and points
  // sampling an RGB565 texture with mirrored wrapping.
  const float wire[] = {-e, -1, e, e, -1, -e, e, -1, e, -e, -1, -e, 0.5f, -1, 5, 0.5f, -1, -20};
  MeshDesc wire_desc;
  wire_desc.positions = wire;
  wire_desc.vertex_count = 6;
  wire_desc.topology = PrimitiveTopology::lines;
  const MeshHandle lines = *backend.create_mesh(wire_desc);
  const float dots[] = {0, 0, -2, 0.3f, 0.2f, -3, -0.4f, -0.1f, -1.5f, 0, 0, 3};
  const float dot_uv[] = {-0.3f, 1.2f, 2.6f, -1.1f, 0.5f, 0.5f, 0, 0};
  MeshDesc dots_desc;
  dots_desc.positions = dots;
  dots_desc.texcoords = dot_uv;
  dots_desc.vertex_count = 4;
  dots_desc.topology = PrimitiveTopology::points;
  const MeshHandle points = *backend.create_mesh(dots_desc);
  const std::uint16_t texels[4] = {0xF800, 0x07E0, 0x001F, 0xFFFF};
  TextureDesc td;
  td.pixels = texels;
  td.width = td.height = 2;
  td.format = TextureFormat::rgb565;
  td.wrap_s = TextureWrapMode::mirrored_repeat;
  td.wrap_t = TextureWrapMode::clamp_to_edge;
  MaterialDesc textured;
  textured.unlit = true;
  textured.base_color_texture = *backend.create_texture(td);
  const MaterialHandle dot_material = *backend.create_material(textured);

  // A quad across the ground's far part, trilinear on a 7x5 LA88 texture (three
  // levels built at creation, not per frame), its texcoords repeating 9 times.
  const float quad[] = {-3, -1, -6, 3, -1, -6, 3, 2, -9, -3, -1, -6, 3, 2, -9, -3, 2, -9};
  const float quad_uv[] = {0, 0, 9, 0, 9, 9, 0, 0, 9, 9, 0, 9};
  MeshDesc quad_desc;
  quad_desc.positions = quad;
  quad_desc.texcoords = quad_uv;
  quad_desc.vertex_count = 6;
  const MeshHandle quad_mesh = *backend.create_mesh(quad_desc);
  std::uint8_t la88[7 * 5 * 2];
  for (std::uint8_t i = 0; i < sizeof la88; ++i) la88[i] = std::uint8_t(i * 37);
  TextureDesc trilinear;
  trilinear.pixels = la88;
  trilinear.width = 7;
  trilinear.height = 5;
  trilinear.format = TextureFormat::la88;
  trilinear.mag_filter = trilinear.min_filter = TextureFilter::linear;
  trilinear.mipmap_filter = MipmapFilter::linear;
  textured.cull = CullMode::none;
  textured.base_color_texture = *backend.create_texture(trilinear);
  const MaterialHandle quad_material = *backend.create_material(textured);

  MaterialDesc blended;
  blended.unlit = true;
  blended.cull = CullMode::none;
  blended.base_color = {1, 0.5f, 0.25f, 0.5f};
  blended.blend = BlendMode::alpha;
  blended.depth_write = false;
  blended.depth_compare = CompareFunc::lequal;
  const MaterialHandle alpha_material = *backend.create_material(blended);
  blended.blend = BlendMode::additive;
  const MaterialHandle additive_material = *backend.create_material(blended);
  MaterialDesc masked = lit;
  masked.base_color.a = 0.6f;
  masked.alpha_cutoff = 0.5f;
  masked.depth_compare = CompareFunc::lequal;  // over the ground they lie on
  const MaterialHandle masked_material = *backend.create_material(masked);

  // A closed sphere drawn double-sided and lit on both sides: its back faces
  // are drawn after its front faces, most of them dropped by the coarse depth
  // test the backend builds over them each frame.
  std::vector<float> ball_positions, ball_normals;
  std::vector<std::uint16_t> ball_indices;
  constexpr int rings = 8, segments = 12;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k <= segments; ++k) {
      const float theta = 3.14159265f * float(r) / rings, phi = 6.2831853f * float(k) / segments;
      const float x = std::sin(theta) * std::cos(phi), y = std::cos(theta), z = std::sin(theta) * std::sin(phi);
      ball_positions.insert(ball_positions.end(), {x - 1.2f, y, z - 3.0f});
      ball_normals.insert(ball_normals.end(), {x, y, z});
    }
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      const auto a = std::uint16_t(r * (segments + 1) + k), b = std::uint16_t(a + segments + 1);
      ball_indices.insert(ball_indices.end(), {a, std::uint16_t(a + 1), b, std::uint16_t(a + 1), std::uint16_t(b + 1), b});
    }
  MeshDesc ball_desc;
  ball_desc.positions = ball_positions.data();
  ball_desc.normals = ball_normals.data();
  ball_desc.vertex_count = std::uint32_t(ball_positions.size() / 3);
  ball_desc.indices16 = ball_indices.data();
  ball_desc.index_count = std::uint32_t(ball_indices.size());
  const MeshHandle ball = *backend.create_mesh(ball_desc);
  MaterialDesc two_sided = lit;
  two_sided.two_sided_lighting = true;
  const MaterialHandle ball_material = *backend.create_material(two_sided);

  std::vector<std::uint16_t> pixels(97 * 61);
  RenderTarget target;
  target.color = {pixels.data(), 97 * 2, 97, 61, PixelFormat::rgb565};
  target.dither = true;
  FrameDesc frame;
  frame.camera.projection = frustum(0.1f, 30.0f);
  frame.lights.count = 4;
  frame.lights.lights[0] = {LightType::ambient, {0.2f, 0.2f, 0.2f}, {}};
  frame.lights.lights[1] = {LightType::directional, {0.8f, 0.7f, 0.6f}, {0.3f, -1.0f, -0.2f}};
  LightDesc& bulb = frame.lights.lights[2];  // a point light just above the ground, within range of it
  bulb.type = LightType::point;
  bulb.color = {2, 1, 0.5f};
  bulb.position = {0, 0, -3};
  bulb.range = 10;
  LightDesc& spot = frame.lights.lights[3];  // a spot shining down and forward
  spot.type = LightType::spot;
  spot.color = {1, 2, 4};
  spot.position = {1, 1, -4};
  spot.direction = {0, -1, -0.5f};
  spot.inner_cone_cos = 0.95f;
  spot.outer_cone_cos = 0.8f;

  std::uint64_t line_and_point_pixels = 0, quad_pixels = 0, blended_pixels = 0, hidden_triangles = 0;
  auto render = [&](int f) {
    ASSERT_TRUE(backend.begin_frame(target, frame).ok());
    DrawDesc d;
    d.mesh = plane;
    d.material = (f % 2) ? flat : gouraud;
    d.model = glm::mat4(1.0f);
    d.model[3][0] = 0.1f * float(f);
    backend.draw(d);
    const std::uint64_t before_lines = backend.stats().pixels_written;
    d.mesh = lines;
    backend.draw(d);
    d.mesh = points;
    d.material = dot_material;
    backend.draw(d);
    line_and_point_pixels = backend.stats().pixels_written - before_lines;
    const std::uint64_t before_quad = backend.stats().pixels_written;
    d.mesh = quad_mesh;
    d.material = quad_material;
    backend.draw(d);
    quad_pixels = backend.stats().pixels_written - before_quad;
    const std::uint64_t before_blend = backend.stats().pixels_written;
    d.material = alpha_material;
    backend.draw(d);
    d.material = additive_material;
    backend.draw(d);
    d.mesh = lines;
    d.material = masked_material;
    backend.draw(d);
    blended_pixels = backend.stats().pixels_written - before_blend;
    d.mesh = ball;
    d.material = ball_material;
    backend.draw(d);
    hidden_triangles = backend.stats().triangles_hidden;
    ASSERT_TRUE(backend.end_frame().ok());
  };
  render(0);
  ASSERT_TRUE(test::allocations_are_counted());
  const long before = test::allocation_count();
  for (int f = 1; f < 20; ++f) render(f);
  EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in frames 2..20";
  EXPECT_GT(backend.stats().pixels_written, 1000u) << "the frames drew something";
  EXPECT_GT(line_and_point_pixels, 60u) << "lines and points drew something";
  EXPECT_GT(quad_pixels, 200u) << "the trilinear quad drew something";
  EXPECT_GT(blended_pixels, 2 * quad_pixels) << "the blended quads and masked lines drew something";
  EXPECT_GT(hidden_triangles, 30u) << "the sphere's back faces were tested against the coarse depth";
}

}  // namespace
}  // namespace facet
