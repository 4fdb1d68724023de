// The order the software backend draws a draw's triangles in (soft_backend.cpp):
// a double-sided opaque draw that tests and writes depth draws its front faces
// first and drops back faces hidden behind them whole (depth_tiles.h). Checked
// against what the order may not change: a closed mesh drawn double-sided gives
// exactly the image of the same mesh with back faces culled (its back faces all
// hidden), for `less` and `lequal`, 32- and 16-bit depth, lit two-sided, Gouraud,
// flat and Phong; each covered pixel is written once. Draws whose result depends
// on the order (blending, no depth test, no depth writes) keep submission order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "backends/soft/soft_backend.h"

namespace facet::test {
namespace {

constexpr int width = 96, height = 72;

glm::mat4 perspective(float n, float f) {
  glm::mat4 m(0.0f);
  m[0][0] = 1.0f / (4.0f / 3.0f);  // 90 degrees vertically, 4:3
  m[1][1] = 1.0f;
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1;
  m[3][2] = -2 * f * n / (f - n);
  return m;
}

// A closed UV sphere of radius 1 at (0, 0, -2), counter-clockwise seen from
// outside, rows from top to bottom: front and back faces alternate in index order.
struct Sphere {
  std::vector<float> positions, normals;
  std::vector<std::uint32_t> indices;

  Sphere(int rings, int segments) {
    for (int r = 0; r <= rings; ++r) {
      const float theta = std::numbers::pi_v<float> * float(r) / float(rings);
      for (int s = 0; s <= segments; ++s) {
        const float phi = 2.0f * std::numbers::pi_v<float> * float(s) / float(segments);
        const float x = std::sin(theta) * std::cos(phi), y = std::cos(theta), z = std::sin(theta) * std::sin(phi);
        positions.insert(positions.end(), {x, y, z - 2.0f});
        normals.insert(normals.end(), {x, y, z});
      }
    }
    for (int r = 0; r < rings; ++r)
      for (int s = 0; s < segments; ++s) {
        const std::uint32_t a = std::uint32_t(r * (segments + 1) + s), b = a + std::uint32_t(segments + 1);
        indices.insert(indices.end(), {a, a + 1, b, a + 1, b + 1, b});
      }
  }
};

struct Frame {
  std::vector<std::uint8_t> pixels;
  BackendStats stats;
};

// Renders draws of (mesh, material) into a fresh target, lit by one sun.
Frame render(soft::SoftBackend& backend, const std::vector<std::pair<MeshHandle, MaterialHandle>>& draws,
             DepthFormat depth = DepthFormat::d32) {
  Frame out;
  out.pixels.assign(std::size_t(width) * height * 4, 0);
  std::vector<std::uint32_t> depth_pixels(std::size_t(width) * height);
  RenderTarget t;
  t.color = {out.pixels.data(), width * 4, width, height, PixelFormat::xrgb8888};
  t.depth = {depth_pixels.data(), width * (depth == DepthFormat::d16 ? 2 : 4), depth};
  FrameDesc frame;
  frame.clear.color_value = {20, 30, 40, 255};
  frame.camera.projection = perspective(0.5f, 10.0f);
  frame.lights.count = 2;
  frame.lights.lights[0].direction = glm::normalize(glm::vec3(0.4f, -0.6f, -0.7f));
  frame.lights.lights[1].type = LightType::ambient;
  frame.lights.lights[1].color = {0.15f, 0.15f, 0.15f};
  EXPECT_TRUE(backend.begin_frame(t, frame).ok());
  for (auto [mesh, material] : draws) {
    DrawDesc d;
    d.mesh = mesh;
    d.material = material;
    backend.draw(d);
  }
  EXPECT_TRUE(backend.end_frame().ok());
  out.stats = backend.stats();
  return out;
}

MeshHandle sphere_mesh(soft::SoftBackend& backend, const Sphere& s) {
  MeshDesc d;
  d.positions = s.positions.data();
  d.normals = s.normals.data();
  d.vertex_count = std::uint32_t(s.positions.size() / 3);
  d.indices32 = s.indices.data();
  d.index_count = std::uint32_t(s.indices.size());
  Result<MeshHandle> m = backend.create_mesh(d);
  EXPECT_TRUE(m.ok());
  return m.ok() ? *m : MeshHandle{};
}

MaterialHandle material(soft::SoftBackend& backend, MaterialDesc d) {
  Result<MaterialHandle> m = backend.create_material(d);
  EXPECT_TRUE(m.ok());
  return m.ok() ? *m : MaterialHandle{};
}

std::uint64_t covered(const Frame& f) {
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < f.pixels.size(); i += 4)
    n += f.pixels[i] != 40 || f.pixels[i + 1] != 30 || f.pixels[i + 2] != 20;
  return n;
}

TEST(DrawOrder, DoubleSidedClosedMeshLooksCulledAndWritesEachPixelOnce) {
  const Sphere sphere(24, 40);
  for (CompareFunc compare : {CompareFunc::less, CompareFunc::lequal})
    for (DepthFormat depth : {DepthFormat::d32, DepthFormat::d16})
      for (Shading shading : {Shading::gouraud, Shading::flat, Shading::phong}) {
        SCOPED_TRACE(testing::Message() << "compare " << int(compare) << " d16 " << (depth == DepthFormat::d16)
                                        << " shading " << int(shading));
        soft::SoftBackend backend;
        const MeshHandle mesh = sphere_mesh(backend, sphere);
        MaterialDesc m;
        m.base_color = {1.0f, 0.8f, 0.6f, 1.0f};
        m.shading = shading;
        m.depth_compare = compare;
        m.two_sided_lighting = true;
        const MaterialHandle single = material(backend, m);
        m.cull = CullMode::none;
        const MaterialHandle both = material(backend, m);

        const Frame culled = render(backend, {{mesh, single}}, depth);
        const Frame sided = render(backend, {{mesh, both}}, depth);
        EXPECT_EQ(sided.pixels, culled.pixels);
        EXPECT_GT(covered(culled), 1000u);
        EXPECT_EQ(culled.stats.pixels_written, covered(culled));
        EXPECT_EQ(sided.stats.pixels_written, covered(culled));  // the back faces wrote nothing
        EXPECT_EQ(sided.stats.triangles_submitted, sphere.indices.size() / 3);
        // Most back faces are dropped before setup; the rest rasterize and fail the depth test.
        EXPECT_GT(sided.stats.triangles_hidden, sphere.indices.size() / 3 / 4);
        // (The poles' triangles have no area, and some others cover no pixel centre.)
        EXPECT_LE(sided.stats.triangles_hidden + sided.stats.triangles_rasterized, sphere.indices.size() / 3);
        EXPECT_EQ(culled.stats.triangles_hidden, 0u);
      }
}

// Two triangles over the same pixels, the first facing away from the viewer
// (red) and nearer, the second facing it (green): drawn as one double-sided
// draw, the result must be theirs drawn one after the other as two draws, in
// submission order, whenever that order shows (checked by the reverse order).
TEST(DrawOrder, OrderDependentDrawsKeepSubmissionOrder) {
  // Counter-clockwise seen from the camera is the front. The back one nearer.
  const float back[] = {-1, -1, -2, 0, 1, -2, 1, -1, -2};
  const float front[] = {-1, -1, -2.5f, 1, -1, -2.5f, 0, 1, -2.5f};
  const float red[] = {1, 0, 0, 0.5f, 1, 0, 0, 0.5f, 1, 0, 0, 0.5f};
  const float green[] = {0, 1, 0, 0.5f, 0, 1, 0, 0.5f, 0, 1, 0, 0.5f};
  struct Case {
    const char* name;
    BlendMode blend;
    bool depth_test, depth_write;
  };
  const Case cases[] = {{"alpha blended", BlendMode::alpha, true, false},
                        {"additive", BlendMode::additive, true, true},
                        {"no depth test", BlendMode::opaque, false, true},
                        {"no depth writes", BlendMode::opaque, true, false}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    soft::SoftBackend backend;
    std::vector<float> both_positions(back, back + 9), both_colors(red, red + 12);
    both_positions.insert(both_positions.end(), front, front + 9);
    both_colors.insert(both_colors.end(), green, green + 12);
    MeshDesc d;
    d.positions = both_positions.data();
    d.colors = both_colors.data();
    d.vertex_count = 6;
    const MeshHandle both = *backend.create_mesh(d);
    d.positions = back, d.colors = red, d.vertex_count = 3;
    const MeshHandle first = *backend.create_mesh(d);
    d.positions = front, d.colors = green;
    const MeshHandle second = *backend.create_mesh(d);
    MaterialDesc m;
    m.unlit = true;
    m.cull = CullMode::none;
    m.blend = c.blend;
    m.depth_test = c.depth_test;
    m.depth_write = c.depth_write;
    const MaterialHandle mat = material(backend, m);

    const Frame one_draw = render(backend, {{both, mat}});
    const Frame in_order = render(backend, {{first, mat}, {second, mat}});
    const Frame reversed = render(backend, {{second, mat}, {first, mat}});
    EXPECT_EQ(one_draw.pixels, in_order.pixels);
    EXPECT_NE(in_order.pixels, reversed.pixels);  // the order shows, so the first check could fail
    EXPECT_EQ(one_draw.stats.triangles_hidden, 0u);
  }
}

}  // namespace
}  // namespace facet::test
