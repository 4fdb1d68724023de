// After the first frame, rendering allocates nothing: a counting global operator
// new watches frames 2..N of a scene that clips, culls, tests depth and dithers.
#include <gtest/gtest.h>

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
  const MaterialHandle gouraud = *backend.create_material(lit);
  lit.shading = Shading::flat;
  const MaterialHandle flat = *backend.create_material(lit);

  std::vector<std::uint16_t> pixels(97 * 61);
  RenderTarget target;
  target.color = {pixels.data(), 97 * 2, 97, 61, PixelFormat::rgb565};
  target.dither = true;
  FrameDesc frame;
  frame.camera.projection = frustum(0.1f, 30.0f);
  frame.lights.count = 2;
  frame.lights.lights[0] = {LightType::ambient, {0.2f, 0.2f, 0.2f}, {}};
  frame.lights.lights[1] = {LightType::directional, {0.8f, 0.7f, 0.6f}, {0.3f, -1.0f, -0.2f}};

  auto render = [&](int f) {
    ASSERT_TRUE(backend.begin_frame(target, frame).ok());
    DrawDesc d;
    d.mesh = plane;
    d.material = (f % 2) ? flat : gouraud;
    d.model = glm::mat4(1.0f);
    d.model[3][0] = 0.1f * float(f);
    backend.draw(d);
    ASSERT_TRUE(backend.end_frame().ok());
  };
  render(0);
  ASSERT_TRUE(test::allocations_are_counted());
  const long before = test::allocation_count();
  for (int f = 1; f < 20; ++f) render(f);
  EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in frames 2..20";
  EXPECT_GT(backend.stats().pixels_written, 1000u) << "the frames drew something";
}

}  // namespace
}  // namespace facet
