// Descriptor validation of topologies, texture formats and wrap modes
// (runtime/render/validate.h), and that both backends take the new fields: the
// soft backend refuses what validation refuses, the null backend records lines,
// points and RGB565 textures and counts them as the soft backend does.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backends/null/null_backend.h"
#include "backends/soft/soft_backend.h"
#include "runtime/render/validate.h"

namespace facet {
namespace {

const float nine_floats[27] = {};  // positions of up to 9 vertices at the origin

MeshDesc unindexed(PrimitiveTopology topology, std::uint32_t vertices) {
  MeshDesc d;
  d.positions = nine_floats;
  d.vertex_count = vertices;
  d.topology = topology;
  d.label = "wire";
  return d;
}

bool mentions(const Status& s, const std::string& text) { return s.message().find(text) != std::string::npos; }

TEST(Validation, CountsMustBeWholePrimitives) {
  const Status odd_lines = validate_mesh_desc(unindexed(PrimitiveTopology::lines, 3));
  EXPECT_EQ(odd_lines.code(), ErrorCode::invalid_argument);
  EXPECT_TRUE(mentions(odd_lines, "mesh 'wire': 3 indices is not a multiple of 2 (lines)")) << odd_lines.message();
  EXPECT_TRUE(validate_mesh_desc(unindexed(PrimitiveTopology::lines, 4)).ok());
  const Status odd_triangles = validate_mesh_desc(unindexed(PrimitiveTopology::triangles, 4));
  EXPECT_EQ(odd_triangles.code(), ErrorCode::invalid_argument);
  EXPECT_TRUE(mentions(odd_triangles, "not a multiple of 3 (triangles)")) << odd_triangles.message();
  for (std::uint32_t n : {1u, 2u, 7u})
    EXPECT_TRUE(validate_mesh_desc(unindexed(PrimitiveTopology::points, n)).ok()) << n;

  const std::uint16_t indices[5] = {0, 1, 1, 2, 2};
  MeshDesc indexed = unindexed(PrimitiveTopology::lines, 3);
  indexed.indices16 = indices;
  indexed.index_count = 5;
  const Status five = validate_mesh_desc(indexed);
  EXPECT_EQ(five.code(), ErrorCode::invalid_argument);
  EXPECT_TRUE(mentions(five, "5 indices is not a multiple of 2 (lines)")) << five.message();
  indexed.index_count = 4;
  EXPECT_TRUE(validate_mesh_desc(indexed).ok());
  indexed.topology = PrimitiveTopology::points;
  indexed.index_count = 5;
  EXPECT_TRUE(validate_mesh_desc(indexed).ok());
}

TEST(Validation, UnknownEnumValuesAreRefused) {
  const Status topology = validate_mesh_desc(unindexed(PrimitiveTopology(7), 3));
  EXPECT_EQ(topology.code(), ErrorCode::unsupported);
  EXPECT_TRUE(mentions(topology, "mesh 'wire': unknown topology 7")) << topology.message();

  const std::uint32_t texel = 0;
  TextureDesc d;
  d.pixels = &texel;
  d.width = d.height = 1;
  d.label = "sky";
  d.format = TextureFormat::rgb565;
  EXPECT_TRUE(validate_texture_desc(d).ok());
  d.format = TextureFormat(4);
  EXPECT_EQ(validate_texture_desc(d).code(), ErrorCode::unsupported);
  EXPECT_TRUE(mentions(validate_texture_desc(d), "texture 'sky': unknown format 4"));
  d.format = TextureFormat::rgba8;
  for (TextureWrapMode mode :
       {TextureWrapMode::repeat, TextureWrapMode::clamp_to_edge, TextureWrapMode::mirrored_repeat}) {
    d.wrap_s = d.wrap_t = mode;
    EXPECT_TRUE(validate_texture_desc(d).ok());
  }
  d.wrap_s = TextureWrapMode(3);
  EXPECT_TRUE(mentions(validate_texture_desc(d), "unknown wrap_s 3"));
  d.wrap_s = TextureWrapMode::repeat;
  d.wrap_t = TextureWrapMode(9);
  EXPECT_EQ(validate_texture_desc(d).code(), ErrorCode::unsupported);
  EXPECT_TRUE(mentions(validate_texture_desc(d), "unknown wrap_t 9"));
}

TEST(Validation, IndicesPerPrimitive) {
  EXPECT_EQ(indices_per_primitive(PrimitiveTopology::triangles), 3u);
  EXPECT_EQ(indices_per_primitive(PrimitiveTopology::lines), 2u);
  EXPECT_EQ(indices_per_primitive(PrimitiveTopology::points), 1u);
  EXPECT_EQ(indices_per_primitive(PrimitiveTopology(3)), 0u);
}

TEST(Validation, SoftBackendRefusesOddLineCounts) {
  soft::SoftBackend backend;
  const Result<MeshHandle> m = backend.create_mesh(unindexed(PrimitiveTopology::lines, 5));
  EXPECT_EQ(m.code(), ErrorCode::invalid_argument);
  EXPECT_TRUE(backend.create_mesh(unindexed(PrimitiveTopology::points, 5)).ok());
}

TEST(Validation, NullBackendTakesLinesPointsAndRgb565) {
  NullBackend backend;
  const MeshHandle lines = *backend.create_mesh(unindexed(PrimitiveTopology::lines, 6));
  const MeshHandle points = *backend.create_mesh(unindexed(PrimitiveTopology::points, 5));
  const MeshHandle triangles = *backend.create_mesh(unindexed(PrimitiveTopology::triangles, 6));
  EXPECT_EQ(backend.create_mesh(unindexed(PrimitiveTopology::lines, 3)).code(), ErrorCode::invalid_argument);
  const std::uint16_t texels[4] = {0xF800, 0x07E0, 0x001F, 0xFFFF};
  TextureDesc td;
  td.pixels = texels;
  td.width = td.height = 2;
  td.format = TextureFormat::rgb565;
  td.wrap_s = TextureWrapMode::mirrored_repeat;
  td.wrap_t = TextureWrapMode::clamp_to_edge;
  MaterialDesc md;
  md.base_color_texture = *backend.create_texture(td);
  const MaterialHandle material = *backend.create_material(md);
  std::uint32_t px[4];
  RenderTarget target;
  target.color = {px, 8, 2, 2, PixelFormat::xrgb8888};
  ASSERT_TRUE(backend.begin_frame(target, {}).ok());
  backend.draw({lines, 0, 0, material});
  backend.draw({points, 0, 0, material});
  backend.draw({triangles, 0, 0, material});
  ASSERT_TRUE(backend.end_frame().ok());
  EXPECT_EQ(backend.stats().draws, 3u);
  EXPECT_EQ(backend.stats().triangles_submitted, 2u) << "lines and points are not triangles";
  EXPECT_EQ(backend.recorded_draws().size(), 3u);
}

}  // namespace
}  // namespace facet
