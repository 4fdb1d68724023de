#include "raster_test_util.h"

#include <gtest/gtest.h>

namespace facet::test {

float ndc_x(std::int64_t sub_x, std::int32_t width) { return float(sub_x) / float(8 * width) - 1.0f; }
float ndc_y(std::int64_t sub_y, std::int32_t height) { return 1.0f - float(sub_y) / float(8 * height); }

Canvas draw_flat(const std::vector<FlatTriangle>& triangles, std::int32_t width, std::int32_t height,
                 BackendStats* stats, CullMode cull) {
  Canvas canvas{width, height, std::vector<std::uint32_t>(std::size_t(width) * height, 0)};
  soft::SoftBackend backend;
  std::vector<float> positions, colors;
  for (const FlatTriangle& t : triangles)
    for (const SubPixel& p : t.v) {
      positions.insert(positions.end(), {ndc_x(p.x, width), ndc_y(p.y, height), 0.0f});
      colors.insert(colors.end(), {float((t.rgb >> 16) & 0xFF) / 255.0f, float((t.rgb >> 8) & 0xFF) / 255.0f,
                                   float(t.rgb & 0xFF) / 255.0f, 1.0f});
    }
  MeshDesc mesh_desc;
  mesh_desc.positions = positions.data();
  mesh_desc.colors = colors.data();
  mesh_desc.vertex_count = std::uint32_t(positions.size() / 3);
  Result<MeshHandle> mesh = backend.create_mesh(mesh_desc);
  EXPECT_TRUE(mesh.ok());
  MaterialDesc material_desc;
  material_desc.unlit = true;
  material_desc.shading = Shading::flat;
  material_desc.cull = cull;
  material_desc.depth_test = false;
  Result<MaterialHandle> material = backend.create_material(material_desc);
  EXPECT_TRUE(material.ok());
  RenderTarget target;
  target.color = {canvas.pixels.data(), width * 4, width, height, PixelFormat::xrgb8888};
  FrameDesc frame;
  frame.clear.color_value = {0, 0, 0, 0};
  EXPECT_TRUE(backend.begin_frame(target, frame).ok());
  DrawDesc draw;
  draw.mesh = *mesh;
  draw.material = *material;
  backend.draw(draw);
  EXPECT_TRUE(backend.end_frame().ok());
  if (stats) *stats = backend.stats();
  for (std::uint32_t& p : canvas.pixels) p &= 0xFFFFFF;  // X is 0xFF: compare colour only
  return canvas;
}

bool reference_covers(const SubPixel v[3], std::int32_t px, std::int32_t py) {
  // Sample point in sub-pixels, doubled so the half-pixel centre is an integer.
  const std::int64_t sx = 2 * (16 * std::int64_t(px) + 8), sy = 2 * (16 * std::int64_t(py) + 8);
  SubPixel p[3];
  for (int i = 0; i < 3; ++i) p[i] = {2 * v[i].x, 2 * v[i].y};
  const std::int64_t area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
  if (area == 0) return false;
  if (area < 0) std::swap(p[1], p[2]);  // clockwise on screen from here on
  for (int i = 0; i < 3; ++i) {
    const SubPixel& a = p[i];
    const SubPixel& b = p[(i + 1) % 3];
    // Cross product of (b - a) and (s - a): positive when s lies on the inner side.
    const std::int64_t cross = (b.x - a.x) * (sy - a.y) - (b.y - a.y) * (sx - a.x);
    if (cross < 0) return false;
    if (cross == 0) {
      const bool top = a.y == b.y && b.x > a.x;  // horizontal, walked rightwards along the top
      const bool left = b.y < a.y;               // walked upwards: the left side
      if (!top && !left) return false;
    }
  }
  return true;
}

}  // namespace facet::test
