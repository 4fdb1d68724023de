#include "tests/soft/every_path_scene.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace facet::test {
namespace {

glm::mat4 frustum(float n, float f) {
  glm::mat4 m(0.0f);
  m[0][0] = m[1][1] = 1.0f;  // 90 degrees, square
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1;
  m[3][2] = -2 * f * n / (f - n);
  return m;
}

}  // namespace

EveryPathScene::EveryPathScene(Backend& backend) : backend_(backend) {
  // A ground plane through the near plane (clipping), and a fan of lit triangles.
  const float e = 50.0f;
  const float ground[] = {-e, -1, e, e, -1, e, e, -1, -e, -e, -1, e, e, -1, -e, -e, -1, -e};
  const float normals[] = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  MeshDesc md;
  md.positions = ground;
  md.normals = normals;
  md.vertex_count = 6;
  plane = *backend.create_mesh(md);
  MaterialDesc lit;
  lit.cull = CullMode::none;
  lit.emissive = {0.05f, 0.1f, 0};
  gouraud = *backend.create_material(lit);
  lit.shading = Shading::flat;
  flat = *backend.create_material(lit);

  // Lines on the ground from behind the eye to beyond the far plane, and points
  // sampling an RGB565 texture with mirrored wrapping.
  const float wire[] = {-e, -1, e, e, -1, -e, e, -1, e, -e, -1, -e, 0.5f, -1, 5, 0.5f, -1, -20};
  MeshDesc wire_desc;
  wire_desc.positions = wire;
  wire_desc.vertex_count = 6;
  wire_desc.topology = PrimitiveTopology::lines;
  lines = *backend.create_mesh(wire_desc);
  const float dots[] = {0, 0, -2, 0.3f, 0.2f, -3, -0.4f, -0.1f, -1.5f, 0, 0, 3};
  const float dot_uv[] = {-0.3f, 1.2f, 2.6f, -1.1f, 0.5f, 0.5f, 0, 0};
  MeshDesc dots_desc;
  dots_desc.positions = dots;
  dots_desc.texcoords = dot_uv;
  dots_desc.vertex_count = 4;
  dots_desc.topology = PrimitiveTopology::points;
  points = *backend.create_mesh(dots_desc);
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
  dot_material = *backend.create_material(textured);

  // A quad across the ground's far part, trilinear on a 7x5 LA88 texture (three
  // levels built at creation, not per frame), its texcoords repeating 9 times.
  const float quad_positions[] = {-3, -1, -6, 3, -1, -6, 3, 2, -9, -3, -1, -6, 3, 2, -9, -3, 2, -9};
  const float quad_uv[] = {0, 0, 9, 0, 9, 9, 0, 0, 9, 9, 0, 9};
  MeshDesc quad_desc;
  quad_desc.positions = quad_positions;
  quad_desc.texcoords = quad_uv;
  quad_desc.vertex_count = 6;
  quad = *backend.create_mesh(quad_desc);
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
  quad_material = *backend.create_material(textured);

  MaterialDesc blended;
  blended.unlit = true;
  blended.cull = CullMode::none;
  blended.base_color = {1, 0.5f, 0.25f, 0.5f};
  blended.blend = BlendMode::alpha;
  blended.depth_write = false;
  blended.depth_compare = CompareFunc::lequal;
  alpha_material = *backend.create_material(blended);
  blended.blend = BlendMode::additive;
  additive_material = *backend.create_material(blended);
  MaterialDesc masked = lit;
  masked.base_color.a = 0.6f;
  masked.alpha_cutoff = 0.5f;
  masked.depth_compare = CompareFunc::lequal;  // over the ground they lie on
  masked_material = *backend.create_material(masked);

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
      const auto a1 = std::uint16_t(a + 1), b1 = std::uint16_t(b + 1);
      ball_indices.insert(ball_indices.end(), {a, a1, b, a1, b1, b});
    }
  MeshDesc ball_desc;
  ball_desc.positions = ball_positions.data();
  ball_desc.normals = ball_normals.data();
  ball_desc.vertex_count = std::uint32_t(ball_positions.size() / 3);
  ball_desc.indices16 = ball_indices.data();
  ball_desc.index_count = std::uint32_t(ball_indices.size());
  ball = *backend.create_mesh(ball_desc);
  MaterialDesc two_sided = lit;
  two_sided.two_sided_lighting = true;
  ball_material = *backend.create_material(two_sided);

  frame_.camera.projection = frustum(0.1f, 30.0f);
  frame_.lights.count = 4;
  frame_.lights.lights[0] = {LightType::ambient, {0.2f, 0.2f, 0.2f}, {}};
  frame_.lights.lights[1] = {LightType::directional, {0.8f, 0.7f, 0.6f}, {0.3f, -1.0f, -0.2f}};
  LightDesc& bulb = frame_.lights.lights[2];  // a point light just above the ground, within range of it
  bulb.type = LightType::point;
  bulb.color = {2, 1, 0.5f};
  bulb.position = {0, 0, -3};
  bulb.range = 10;
  LightDesc& spot = frame_.lights.lights[3];  // a spot shining down and forward
  spot.type = LightType::spot;
  spot.color = {1, 2, 4};
  spot.position = {1, 1, -4};
  spot.direction = {0, -1, -0.5f};
  spot.inner_cone_cos = 0.95f;
  spot.outer_cone_cos = 0.8f;
}

}  // namespace facet::test
