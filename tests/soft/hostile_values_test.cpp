// The rasterizer is total (issue 20): NaN, infinite and enormous positions,
// texture coordinates and transforms reach the software backend with a defined
// result. A triangle, segment or point with a vertex whose clip coordinates are
// not finite or beyond max_clip_coordinate draws nothing; texture coordinates of
// any value draw the triangle's pixels (the coordinate saturates). GCC's UBSan
// does not catch float-to-int overflow, so the snapping steps are also checked
// directly for the integers they give.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "backends/soft/clipper.h"
#include "backends/soft/snap.h"
#include "backends/soft/soft_backend.h"

namespace facet::test {
namespace {

constexpr float nan_f = std::numeric_limits<float>::quiet_NaN();
constexpr float inf_f = std::numeric_limits<float>::infinity();
constexpr std::int32_t size = 16;

struct Shape {
  std::vector<float> positions;  // 3 a vertex
  std::vector<float> texcoords;  // 2 a vertex, or none
  PrimitiveTopology topology = PrimitiveTopology::triangles;
  glm::mat4 model = glm::mat4(1.0f);
  glm::mat4 projection = glm::mat4(1.0f);
};

struct Drawn {
  std::vector<std::uint32_t> pixels;
  BackendStats stats;
  int lit() const {
    int n = 0;
    for (std::uint32_t p : pixels) n += (p & 0xFFFFFF) != 0;
    return n;
  }
};

// Draws the shape unlit white (textured by a 2x2 white texture when it has
// texcoords) on black, depth test on, no culling.
Drawn draw(const Shape& shape) {
  soft::SoftBackend backend;
  MeshDesc mesh;
  mesh.positions = shape.positions.data();
  mesh.texcoords = shape.texcoords.empty() ? nullptr : shape.texcoords.data();
  mesh.vertex_count = std::uint32_t(shape.positions.size() / 3);
  mesh.topology = shape.topology;
  MaterialDesc material;
  material.unlit = true;
  material.cull = CullMode::none;
  const std::uint32_t white[4] = {0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF};
  TextureDesc texture;
  texture.pixels = white;
  texture.width = texture.height = 2;
  texture.mag_filter = texture.min_filter = TextureFilter::linear;
  texture.mipmap_filter = MipmapFilter::linear;
  if (mesh.texcoords) material.base_color_texture = *backend.create_texture(texture);
  Drawn out{std::vector<std::uint32_t>(std::size_t(size) * size, 0), {}};
  RenderTarget target;
  target.color = {out.pixels.data(), size * 4, size, size, PixelFormat::xrgb8888};
  FrameDesc frame;
  frame.camera.projection = shape.projection;
  EXPECT_TRUE(backend.begin_frame(target, frame).ok());
  DrawDesc d;
  d.mesh = *backend.create_mesh(mesh);
  d.material = *backend.create_material(material);
  d.model = shape.model;
  backend.draw(d);
  EXPECT_TRUE(backend.end_frame().ok());
  out.stats = backend.stats();
  return out;
}

// A triangle over the lower left half of the viewport.
Shape half_screen() { return {{-1.0f, -1.0f, 0.0f, 1.0f, -1.0f, 0.0f, -1.0f, 1.0f, 0.0f}, {}}; }

TEST(HostileValues, TheReferenceTriangleDraws) {
  const Drawn d = draw(half_screen());
  EXPECT_EQ(d.stats.triangles_rasterized, 1u);
  EXPECT_GT(d.lit(), 100);
}

#if !FACET_FIXED_POINT
// The float build's values that Q16.16 cannot hold (the fixed build saturates
// them when they become real, fixed.h).
TEST(HostileValues, ATriangleWithANonFiniteOrEnormousVertexDrawsNothing) {
  for (float bad : {nan_f, inf_f, -inf_f, 1e38f, -1e38f, 3e18f})
    for (int coordinate = 0; coordinate < 3; ++coordinate) {
      Shape s = half_screen();
      s.positions[3 + coordinate] = bad;
      const Drawn d = draw(s);
      EXPECT_EQ(d.lit(), 0) << bad << " in coordinate " << coordinate;
      EXPECT_EQ(d.stats.triangles_rasterized, 0u) << bad << " in coordinate " << coordinate;
    }
}

TEST(HostileValues, ATransformOfNonFiniteOrEnormousValuesDrawsNothing) {
  for (float bad : {nan_f, inf_f, 1e38f, -1e38f}) {
    Shape translated = half_screen();
    translated.model[3][0] = bad;
    EXPECT_EQ(draw(translated).lit(), 0) << bad;
    Shape scaled = half_screen();
    scaled.model = glm::scale(glm::mat4(1.0f), glm::vec3(bad));
    EXPECT_EQ(draw(scaled).lit(), 0) << bad;
    Shape projected = half_screen();
    projected.projection[2][3] = bad;  // w = bad x z + 1
    projected.positions[2] = projected.positions[5] = projected.positions[8] = -0.5f;
    EXPECT_EQ(draw(projected).lit(), 0) << bad;
  }
}

TEST(HostileValues, APerspectiveTriangleReachingBehindTheEyeFromFarAwayIsClipped) {
  Shape s{{-1.0f, -1.0f, -2.0f, 1e17f, -1.0f, 5.0f, -1.0f, 1.0f, -2.0f}, {}};
  s.projection = glm::perspective(1.0f, 1.0f, 0.5f, 100.0f);
  const Drawn first = draw(s);
  EXPECT_GE(first.stats.triangles_rasterized, 1u);
  EXPECT_EQ(draw(s).pixels, first.pixels);  // the same each time: nothing undefined in between
}

TEST(HostileValues, LinesAndPointsWithANonFiniteEndDrawNothing) {
  Shape line{{-1.0f, 0.0f, 0.0f, nan_f, 0.5f, 0.0f, -1.0f, -0.5f, 0.0f, inf_f, -0.5f, 0.0f}, {}};
  line.topology = PrimitiveTopology::lines;
  EXPECT_EQ(draw(line).lit(), 0);
  Shape points{{nan_f, 0.0f, 0.0f, 0.0f, inf_f, 0.0f, 0.0f, 0.0f, 1e38f}, {}};
  points.topology = PrimitiveTopology::points;
  EXPECT_EQ(draw(points).lit(), 0);
}
#endif

TEST(HostileValues, AnyTextureCoordinatesDrawTheTrianglesPixels) {
  const int reference = draw(half_screen()).lit();
  const float values[] = {nan_f, inf_f, -inf_f, 1e38f, -1e38f, 3e9f, -3e9f, 0.5f};
  for (float a : values)
    for (float b : values) {
      Shape s = half_screen();
      s.texcoords = {a, b, b, a, 0.0f, a};
      const Drawn d = draw(s);
      EXPECT_EQ(d.lit(), reference) << a << ", " << b;  // every covered pixel samples white
    }
}

// snap_vertex on the degenerate vertex clipping can leave (w = 0: an edge
// through the clip-space origin): the fixed build would divide by zero, the
// float build convert 0 / 0 to an integer. Both give a vertex on the grid.
TEST(HostileValues, AVertexAtWZeroSnapsWithinTheScreensRange) {
  constexpr std::int32_t limit = soft::max_screen_pixels << soft::subpixel_bits;
  for (float x : {0.0f, 1.0f, -1.0f}) {
    soft::ClipVertex v;
    v.position = rvec4(real(x), real(x), real(0), real(0));
    const soft::ScreenVertex s = soft::snap_vertex(v, {0, 0, size, size});
    EXPECT_LE(std::abs(s.x), limit) << x;
    EXPECT_LE(std::abs(s.y), limit) << x;
  }
}

#if !FACET_FIXED_POINT
TEST(HostileValues, SnappingSaturatesEveryValue) {
  soft::ClipVertex v;
  v.position = rvec4(0.0f, 0.0f, 0.0f, 1.0f);
  for (int i = 0; i < soft::max_varyings; ++i) v.varyings[i] = 1e38f;
  soft::ScreenVertex s = soft::snap_vertex(v, {0, 0, size, size});
  for (int i = 0; i < soft::max_varyings; ++i) EXPECT_EQ(s.varyings[i], INT32_MAX) << i;
  for (int i = 0; i < soft::max_varyings; ++i) v.varyings[i] = -inf_f;
  s = soft::snap_vertex(v, {0, 0, size, size});
  for (int i = 0; i < soft::max_varyings; ++i) EXPECT_EQ(s.varyings[i], INT32_MIN) << i;
  for (int i = 0; i < soft::max_varyings; ++i) v.varyings[i] = nan_f;
  v.position = rvec4(0.0f, 0.0f, nan_f, 1.0f);
  s = soft::snap_vertex(v, {0, 0, size, size});
  for (int i = 0; i < soft::max_varyings; ++i) EXPECT_EQ(s.varyings[i], 0) << i;
  EXPECT_EQ(s.z, 0u);  // NaN depth: 0, the near plane
  EXPECT_EQ(soft::snap_color(rvec4(nan_f, inf_f, -inf_f, 1e38f)).r, 0);
  EXPECT_EQ(soft::snap_color(rvec4(nan_f, inf_f, -inf_f, 1e38f)).g, soft::linear_one);
  EXPECT_EQ(soft::snap_color(rvec4(nan_f, inf_f, -inf_f, 1e38f)).a, 255);
}

TEST(HostileValues, OutcodesMarkNonFiniteAndEnormousVertices) {
  const real guard(2);
  EXPECT_EQ(soft::clip_outcode(rvec4(0.0f, 0.0f, 0.0f, 1.0f), guard), 0);
  for (float bad : {nan_f, inf_f, -inf_f, 1e38f, 2 * soft::max_clip_coordinate}) {
    EXPECT_TRUE(soft::clip_outcode(rvec4(bad, 0.0f, 0.0f, 1.0f), guard) & soft::clip_invalid) << bad;
    EXPECT_TRUE(soft::clip_outcode(rvec4(0.0f, 0.0f, 0.0f, bad), guard) & soft::clip_invalid) << bad;
  }
  EXPECT_FALSE(soft::clip_outcode(rvec4(soft::max_clip_coordinate, 0.0f, 0.0f, 1.0f), guard) & soft::clip_invalid);
}
#endif

}  // namespace
}  // namespace facet::test
