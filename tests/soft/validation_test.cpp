// Descriptor validation of topologies, texture formats and wrap modes
// (runtime/backend/validate.h), and that both backends take the new fields: the
// soft backend refuses what validation refuses, the null backend records lines,
// points and RGB565 textures and counts them as the soft backend does; dynamic
// meshes and their updates (validate_mesh_update), refused alike by validation
// and the null backend, which counts the updates it takes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backends/null/null_backend.h"
#include "backends/soft/soft_backend.h"
#include "runtime/backend/validate.h"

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
  null::NullBackend backend;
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

MeshDesc dynamic_quads(std::uint32_t vertices) {
  MeshDesc d = unindexed(PrimitiveTopology::triangles, vertices);
  d.positions = nullptr;  // a dynamic mesh may start all zero
  d.dynamic = true;
  d.label = "sparks";
  return d;
}

TEST(Validation, DynamicMeshesHaveNoNormalsJointsOrMorphTargets) {
  EXPECT_TRUE(validate_mesh_desc(dynamic_quads(6)).ok()) << "no positions: all zero";
  MeshDesc fixed = dynamic_quads(6);
  fixed.dynamic = false;
  EXPECT_TRUE(mentions(validate_mesh_desc(fixed), "mesh 'sparks': no positions"));

  MeshDesc lit = dynamic_quads(6);
  lit.normals = nine_floats;
  const Status normals = validate_mesh_desc(lit);
  EXPECT_EQ(normals.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(normals.message(), "mesh 'sparks': a dynamic mesh has no normals");
  lit.dynamic = false;
  lit.positions = nine_floats;
  EXPECT_TRUE(validate_mesh_desc(lit).ok()) << "normals are refused only on dynamic meshes";

  const std::uint16_t joints[24] = {};
  float weights[24] = {};
  for (int v = 0; v < 6; ++v) weights[4 * v] = 1.0f;
  MeshDesc skinned = dynamic_quads(6);
  skinned.joints = joints;
  skinned.weights = weights;
  skinned.joint_count = 1;
  const Status skin = validate_mesh_desc(skinned);
  EXPECT_EQ(skin.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(skin.message(), "mesh 'sparks': a dynamic mesh has no joints or weights");

  const MorphTargetDesc target{nine_floats, nullptr};
  MeshDesc morphed = dynamic_quads(6);
  morphed.morph_targets = &target;
  morphed.morph_target_count = 1;
  const Status morph = validate_mesh_desc(morphed);
  EXPECT_EQ(morph.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(morph.message(), "mesh 'sparks': a dynamic mesh has no morph targets");

  MeshDesc odd = dynamic_quads(5);
  EXPECT_TRUE(mentions(validate_mesh_desc(odd), "not a multiple of 3")) << "the usual checks still apply";
}

TEST(Validation, MeshUpdatesStayWithinADynamicMeshsCapacity) {
  MeshUpdateDesc update;
  update.vertex_count = 8;
  EXPECT_TRUE(validate_mesh_update(update, "sparks", true, 8).ok()) << "the whole capacity";
  update.vertex_count = 0;
  EXPECT_TRUE(validate_mesh_update(update, "sparks", true, 8).ok()) << "nothing to rewrite";
  update.vertex_count = 9;
  const Status over = validate_mesh_update(update, "sparks", true, 8);
  EXPECT_EQ(over.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(over.message(), "mesh 'sparks': update of 9 vertices, over its capacity of 8");
  update.vertex_count = 1;
  const Status fixed = validate_mesh_update(update, "rock", false, 8);
  EXPECT_EQ(fixed.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(fixed.message(), "mesh 'rock': update_mesh of a mesh that is not dynamic");
  EXPECT_EQ(validate_mesh_update(update, nullptr, false, 8).message(),
            "mesh: update_mesh of a mesh that is not dynamic");
}

TEST(Validation, NullBackendCountsTheUpdatesItTakes) {
  null::NullBackend backend;
  const MeshHandle sparks = *backend.create_mesh(dynamic_quads(6));
  const MeshHandle rock = *backend.create_mesh(unindexed(PrimitiveTopology::triangles, 6));
  ASSERT_TRUE(backend.mesh_info(sparks) && backend.mesh_info(rock));
  EXPECT_TRUE(backend.mesh_info(sparks)->dynamic);
  EXPECT_FALSE(backend.mesh_info(rock)->dynamic);
  const float positions[9] = {};
  MeshUpdateDesc update;
  update.positions = positions;
  update.vertex_count = 3;
  ASSERT_TRUE(backend.update_mesh(sparks, update).ok());
  update.vertex_count = 6;
  ASSERT_TRUE(backend.update_mesh(sparks, update).ok());
  EXPECT_EQ(backend.mesh_info(sparks)->updates, 2u);
  EXPECT_EQ(backend.mesh_info(sparks)->last_update_vertex_count, 6u);

  update.vertex_count = 7;
  const Status over = backend.update_mesh(sparks, update);
  EXPECT_EQ(over.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(over.message(), "mesh 'sparks': update of 7 vertices, over its capacity of 6");
  update.vertex_count = 3;
  const Status fixed = backend.update_mesh(rock, update);
  EXPECT_EQ(fixed.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(fixed.message(), "mesh 'wire': update_mesh of a mesh that is not dynamic");
  EXPECT_EQ(backend.mesh_info(sparks)->updates, 2u) << "refused updates are not counted";
  EXPECT_EQ(backend.mesh_info(sparks)->last_update_vertex_count, 6u);
  EXPECT_EQ(backend.mesh_info(rock)->updates, 0u);
}

}  // namespace
}  // namespace facet
