// Lines and points of the software backend against analytic pixel sets: the
// diamond-exit rule for horizontal, vertical, diagonal and shallow segments and
// against an independent exact reference for random ones, the rule for shared
// endpoints (closed squares, strips), clipping by the near plane, the depth test
// against triangles, points at pixel centres and edges, exact colour and depth at
// the ends, and per-vertex lighting. Vertices sit at exact sub-pixel positions
// (identity camera, power-of-two viewport, raster_test_util.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "backends/soft/soft_backend.h"
#include "raster_test_util.h"
#include "runtime/core/random.h"
#include "tests/support/srgb.h"

namespace facet::test {
namespace {

using PixelSet = std::set<std::pair<std::int32_t, std::int32_t>>;

struct LineVertex {
  SubPixel p;
  float z = 0;
  float r = 1, g = 1, b = 1;
};

// Sub-pixel position of the centre of pixel (px, py).
SubPixel centre(std::int64_t px, std::int64_t py) { return {16 * px + 8, 16 * py + 8}; }

// Without a depth test every write counts in pixels_written, so a pixel drawn
// twice shows there; the depth tests ask for one.
MaterialDesc unlit(bool depth_test = false) {
  MaterialDesc d;
  d.unlit = true;
  d.depth_test = depth_test;
  return d;
}

// A canvas with a backend, a d32 depth buffer and an unlit white material:
// mesh() uploads vertices (in order, or through indices) as the given topology.
class Lines {
 public:
  Lines(std::int32_t w, std::int32_t h) : width(w), height(h), pixels(std::size_t(w) * h, 0), depth(pixels.size()) {}

  MeshHandle mesh(const std::vector<LineVertex>& vs, PrimitiveTopology topology,
                  const std::vector<std::uint16_t>& indices = {}) {
    std::vector<float> p, c;
    for (const LineVertex& v : vs) {
      p.insert(p.end(), {ndc_x(v.p.x, width), ndc_y(v.p.y, height), v.z});
      c.insert(c.end(), {v.r, v.g, v.b, 1.0f});
    }
    MeshDesc d;
    d.positions = p.data();
    d.colors = c.data();
    d.vertex_count = std::uint32_t(vs.size());
    d.indices16 = indices.empty() ? nullptr : indices.data();
    d.index_count = std::uint32_t(indices.size());
    d.topology = topology;
    Result<MeshHandle> m = backend.create_mesh(d);
    EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
    return m.ok() ? *m : MeshHandle{};
  }

  MaterialHandle material(MaterialDesc d = unlit()) {
    Result<MaterialHandle> m = backend.create_material(d);
    EXPECT_TRUE(m.ok());
    return *m;
  }

  // Draws in order into the cleared canvas.
  void render_draws(const std::vector<DrawDesc>& draws) {
    RenderTarget t;
    t.color = {pixels.data(), width * 4, width, height, PixelFormat::xrgb8888};
    t.depth = {depth.data(), width * 4, DepthFormat::d32};
    frame.clear.color_value = {0, 0, 0, 0};
    ASSERT_TRUE(backend.begin_frame(t, frame).ok());
    for (const DrawDesc& d : draws) backend.draw(d);
    ASSERT_TRUE(backend.end_frame().ok());
    for (std::uint32_t& px : pixels) px &= 0xFFFFFF;  // X is 0xFF: compare colour only
  }
  void render(const std::vector<std::pair<MeshHandle, MaterialHandle>>& draws) {
    std::vector<DrawDesc> ds;
    for (auto [mesh, material] : draws) ds.push_back({mesh, 0, 0, material});
    render_draws(ds);
  }

  // Draws the vertices as one unlit mesh and returns the pixels that are not black.
  PixelSet draw(const std::vector<LineVertex>& vs, PrimitiveTopology topology = PrimitiveTopology::lines,
                const std::vector<std::uint16_t>& indices = {}) {
    render({{mesh(vs, topology, indices), material()}});
    return lit();
  }

  PixelSet lit() const {
    PixelSet s;
    for (std::int32_t y = 0; y < height; ++y)
      for (std::int32_t x = 0; x < width; ++x)
        if (at(x, y) != 0) s.insert({x, y});
    return s;
  }

  std::uint32_t at(std::int32_t x, std::int32_t y) const { return pixels[std::size_t(y) * width + x]; }
  std::uint32_t depth_at(std::int32_t x, std::int32_t y) const { return depth[std::size_t(y) * width + x]; }
  std::uint8_t red(std::int32_t x, std::int32_t y) const { return std::uint8_t(at(x, y) >> 16); }

  std::int32_t width, height;
  std::vector<std::uint32_t> pixels, depth;
  soft::SoftBackend backend;
  FrameDesc frame;
};

PixelSet row_of(std::int32_t y, std::int32_t x0, std::int32_t x1) {
  PixelSet s;
  for (std::int32_t x = x0; x <= x1; ++x) s.insert({x, y});
  return s;
}

// ---- an independent reference: GL's diamond-exit rule in exact rationals -----

struct Fraction {
  std::int64_t n, d;  // d > 0
};
bool less(Fraction a, Fraction b) { return a.n * b.d < b.n * a.d; }
bool equal(Fraction a, Fraction b) { return a.n * b.d == b.n * a.d; }

// Does the segment s -> e meet the open diamond |x - cx| + |y - cy| < 8 ?
// The four sides are open half-planes sx (x - cx) + sy (y - cy) < 8; t runs over
// the closed [0, 1].
bool meets_diamond(SubPixel s, SubPixel e, std::int64_t cx, std::int64_t cy) {
  Fraction lo{0, 1}, hi{1, 1};
  bool lo_open = false, hi_open = false;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const std::int64_t a = sx * (s.x - cx) + sy * (s.y - cy);    // value at t = 0
      const std::int64_t b = sx * (e.x - s.x) + sy * (e.y - s.y);  // change per unit t
      if (b == 0) {
        if (a >= 8) return false;
        continue;
      }
      Fraction bound = b > 0 ? Fraction{8 - a, b} : Fraction{a - 8, -b};  // t < bound, or t > bound
      if (b > 0 && (less(bound, hi) || equal(bound, hi))) hi = bound, hi_open = true;
      if (b < 0 && (less(lo, bound) || equal(lo, bound))) lo = bound, lo_open = true;
    }
  return less(lo, hi) || (equal(lo, hi) && !lo_open && !hi_open);
}

bool in_diamond(SubPixel p, std::int64_t cx, std::int64_t cy) { return std::abs(p.x - cx) + std::abs(p.y - cy) < 8; }

PixelSet reference_line(SubPixel s, SubPixel e, std::int32_t w, std::int32_t h) {
  PixelSet out;
  for (std::int32_t y = 0; y < h; ++y)
    for (std::int32_t x = 0; x < w; ++x) {
      const SubPixel c = centre(x, y);
      if (meets_diamond(s, e, c.x, c.y) && !in_diamond(e, c.x, c.y)) out.insert({x, y});
    }
  return out;
}

// True when the segment crosses a major-axis centre line exactly on a pixel
// boundary: it touches two diamonds at their shared corner, where GL leaves the
// choice to a perturbation (the backend takes the pixel below / right).
bool touches_a_corner(SubPixel s, SubPixel e) {
  const bool steep = std::abs(e.y - s.y) > std::abs(e.x - s.x);
  const std::int64_t a0 = steep ? s.y : s.x, a1 = steep ? e.y : e.x;
  const std::int64_t b0 = steep ? s.x : s.y, b1 = steep ? e.x : e.y;
  for (std::int64_t c = std::min(a0, a1) / 16 - 1; c <= std::max(a0, a1) / 16 + 1; ++c) {
    const std::int64_t a = 16 * c + 8;
    if (a < std::min(a0, a1) || a > std::max(a0, a1) || a0 == a1) continue;
    const std::int64_t num = b0 * (a1 - a0) + (a - a0) * (b1 - b0);  // minor coordinate times (a1 - a0)
    if (num % (16 * (a1 - a0)) == 0) return true;
  }
  return false;
}

// ---- exact pixel sets --------------------------------------------------------

TEST(Lines, HorizontalCoversCentresFromStartUpToEnd) {
  Lines l(16, 8);
  EXPECT_EQ(l.draw({{centre(2, 5)}, {centre(10, 5)}}), row_of(5, 2, 9));
  Lines back(16, 8);  // the other way round: the start is drawn, the end is not
  EXPECT_EQ(back.draw({{centre(10, 5)}, {centre(2, 5)}}), row_of(5, 3, 10));
  Lines off(16, 8);  // between centres: columns whose centre lies in [S.x, E.x)
  EXPECT_EQ(off.draw({{{16 * 2 + 11, 16 * 5 + 3}}, {{16 * 9 + 8, 16 * 5 + 3}}}), row_of(5, 3, 8));
}

TEST(Lines, VerticalCoversOneColumn) {
  Lines l(8, 16);
  PixelSet expected;
  for (int y = 1; y <= 8; ++y) expected.insert({4, y});
  EXPECT_EQ(l.draw({{centre(4, 1)}, {centre(4, 9)}}), expected);
}

TEST(Lines, DiagonalsStepOnePixelPerColumn) {
  Lines down(16, 16);
  PixelSet expected;
  for (int k = 1; k <= 8; ++k) expected.insert({k, k});
  EXPECT_EQ(down.draw({{centre(1, 1)}, {centre(9, 9)}}), expected);
  Lines up(16, 16);
  expected.clear();
  for (int c = 1; c <= 8; ++c) expected.insert({c, 10 - c});
  EXPECT_EQ(up.draw({{centre(1, 9)}, {centre(9, 1)}}), expected);
}

// Slope 1/4 from (8, 8) to (264, 72): y at column c's centre is 8 + 4c, so rows
// step every four columns; at c = 2, 6, 10, 14 the line passes exactly through
// a pixel corner (y = 16, 32, 48, 64) and takes the pixel below it.
TEST(Lines, ShallowLineFollowsTheRowAtEachColumnCentre) {
  Lines l(32, 8);
  PixelSet expected;
  for (int c = 0; c < 16; ++c) expected.insert({c, (8 + 4 * c) / 16});
  EXPECT_EQ(l.draw({{{8, 8}}, {{264, 72}}}), expected);
  // Steep, the same rule with x and y exchanged: the tie takes the pixel to the right.
  Lines steep(8, 32);
  expected.clear();
  for (int r = 0; r < 16; ++r) expected.insert({(8 + 4 * r) / 16, r});
  EXPECT_EQ(steep.draw({{{8, 8}}, {{72, 264}}}), expected);
}

TEST(Lines, RandomSegmentsMatchTheDiamondExitRule) {
  Random random(20240611);
  int compared = 0;
  for (int i = 0; i < 400; ++i) {
    const SubPixel s{random.next_in(0, 32 * 16 - 1), random.next_in(0, 32 * 16 - 1)};
    const SubPixel e{random.next_in(0, 32 * 16 - 1), random.next_in(0, 32 * 16 - 1)};
    if (touches_a_corner(s, e)) continue;
    Lines l(32, 32);
    ASSERT_EQ(l.draw({{s}, {e}}), reference_line(s, e, 32, 32)) << s.x << "," << s.y << " -> " << e.x << "," << e.y;
    ++compared;
  }
  EXPECT_GT(compared, 300);
}

TEST(Lines, SegmentWithinOneDiamondDrawsNothing) {
  Lines l(8, 8);
  EXPECT_TRUE(l.draw({{{3 * 16 + 6, 3 * 16 + 8}}, {{3 * 16 + 11, 3 * 16 + 9}}}).empty());
  EXPECT_EQ(l.backend.stats().pixels_written, 0u);
  EXPECT_TRUE(l.draw({{centre(2, 2)}, {centre(2, 2)}}).empty());
}

// ---- shared endpoints ----------------------------------------------------------

// A closed square as a line list of 4 segments over 4 shared vertices: each
// corner belongs to the segment that starts there, so every pixel of the outline
// is written exactly once, corners included.
TEST(Lines, ClosedSquareWritesEachCornerOnce) {
  const std::vector<std::uint16_t> loop = {0, 1, 1, 2, 2, 3, 3, 0};
  for (bool backwards : {false, true}) {
    Lines l(16, 16);
    std::vector<LineVertex> corners = {{centre(2, 2)}, {centre(12, 2)}, {centre(12, 12)}, {centre(2, 12)}};
    if (backwards) std::reverse(corners.begin(), corners.end());
    const PixelSet drawn = l.draw(corners, PrimitiveTopology::lines, loop);
    EXPECT_EQ(drawn.size(), 40u);
    EXPECT_EQ(l.backend.stats().pixels_written, 40u) << "a pixel written twice";
    for (auto corner : {std::pair{2, 2}, {12, 2}, {12, 12}, {2, 12}}) EXPECT_TRUE(drawn.count(corner));
    EXPECT_EQ(l.backend.stats().triangles_submitted, 0u);
    EXPECT_EQ(l.backend.stats().draws, 1u);
  }
}

// The same with corners off the pixel centres but inside their diamonds, and a
// slanted quadrilateral: writes equal distinct pixels, each corner drawn.
TEST(Lines, LoopWithCornersInsideDiamondsWritesEachPixelOnce) {
  const std::vector<std::uint16_t> loop = {0, 1, 1, 2, 2, 3, 3, 0};
  const std::vector<std::vector<SubPixel>> shapes = {
      {{2 * 16 + 11, 2 * 16 + 6}, {12 * 16 + 5, 2 * 16 + 9}, {12 * 16 + 9, 12 * 16 + 12}, {2 * 16 + 4, 12 * 16 + 7}},
      {{3 * 16 + 9, 1 * 16 + 7}, {13 * 16 + 6, 4 * 16 + 10}, {10 * 16 + 8, 13 * 16 + 5}, {1 * 16 + 10, 9 * 16 + 8}}};
  for (const std::vector<SubPixel>& shape : shapes) {
    Lines l(16, 16);
    std::vector<LineVertex> vs;
    for (SubPixel p : shape) vs.push_back({p});
    const PixelSet drawn = l.draw(vs, PrimitiveTopology::lines, loop);
    EXPECT_EQ(l.backend.stats().pixels_written, drawn.size()) << "a pixel written twice";
    for (SubPixel p : shape) EXPECT_TRUE(drawn.count({std::int32_t(p.x / 16), std::int32_t(p.y / 16)}));
  }
}

// Each segment of random strips whose vertices lie in diamonds: the shared
// vertex's pixel is drawn by the segment starting there, never by the one ending.
TEST(Lines, StripVertexPixelBelongsToTheNextSegment) {
  Random random(7);
  for (int strip = 0; strip < 40; ++strip) {
    std::vector<SubPixel> points;
    for (int i = 0; i < 4; ++i) {
      const SubPixel c = centre(random.next_in(1, 30), random.next_in(1, 30));
      const std::int64_t dx = random.next_in(-3, 3), dy = random.next_in(-3, 3);
      points.push_back({c.x + dx, c.y + dy});  // |dx| + |dy| < 8: inside the diamond
    }
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      Lines ending(32, 32), starting(32, 32);
      const std::pair<std::int32_t, std::int32_t> joint{std::int32_t(points[i].x / 16), std::int32_t(points[i].y / 16)};
      if (points[i - 1].x / 16 == joint.first && points[i - 1].y / 16 == joint.second) continue;
      if (points[i + 1].x / 16 == joint.first && points[i + 1].y / 16 == joint.second) continue;
      EXPECT_FALSE(ending.draw({{points[i - 1]}, {points[i]}}).count(joint));
      EXPECT_TRUE(starting.draw({{points[i]}, {points[i + 1]}}).count(joint));
    }
  }
}

// ---- clipping ------------------------------------------------------------------

glm::mat4 frustum(float n, float f) {  // glFrustum(-n, n, -n, n, n, f): 90 degrees, square
  glm::mat4 m(0.0f);
  m[0][0] = m[1][1] = 1.0f;
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1;
  m[3][2] = -2 * f * n / (f - n);
  return m;
}

// From behind the eye (z = +1) to in front (z = -4) at x = 0.5, y = 0: the
// visible part runs from the near plane (z = -1, ndc x = 0.5, pixel x 48) to
// ndc x = 0.125 (pixel x 36). Without clipping the part behind the eye would
// fold over to the left half.
TEST(Lines, NearPlaneClipsTheSegment) {
  for (bool reversed : {false, true}) {
    Lines l(64, 64);
    l.frame.camera.projection = frustum(1.0f, 100.0f);
    std::vector<float> p = {0.5f, 0, 1, 0.5f, 0, -4};
    if (reversed) p = {0.5f, 0, -4, 0.5f, 0, 1};
    MeshDesc d;
    d.positions = p.data();
    d.vertex_count = 2;
    d.topology = PrimitiveTopology::lines;
    l.render({{*l.backend.create_mesh(d), l.material()}});
    // Column centres strictly between sub-pixel x 576 and 768, either way; y = 0
    // is the boundary between rows 31 and 32: the line takes row 32.
    EXPECT_EQ(l.lit(), row_of(32, 36, 47));
  }
  Lines behind(16, 16);
  behind.frame.camera.projection = frustum(1.0f, 100.0f);
  const float p[] = {0.5f, 0, 1, -0.5f, 0.2f, 3};
  MeshDesc d;
  d.positions = p;
  d.vertex_count = 2;
  d.topology = PrimitiveTopology::lines;
  behind.render({{*behind.backend.create_mesh(d), behind.material()}});
  EXPECT_EQ(behind.backend.stats().pixels_written, 0u);
}

// A line far longer than the guard band still draws exactly its pixels on screen.
TEST(Lines, HugeLineIsClippedAndDrawsItsVisiblePixels) {
  Lines l(32, 32);
  const float y = -0.5f + 1.0f / 64.0f;
  const float p[] = {-5000.0f, y, 0, 5000.0f, y, 0};
  MeshDesc d;
  d.positions = p;
  d.vertex_count = 2;
  d.topology = PrimitiveTopology::lines;
  l.render({{*l.backend.create_mesh(d), l.material()}});
  // ndc y = -0.5 + 1/64 is sub-pixel y 384 - 4 = 380: row 23, every column.
  EXPECT_EQ(l.lit(), row_of(23, 0, 31));
}

// ---- depth -----------------------------------------------------------------------

// A triangle at z = 0 over the whole canvas, and a line from z = -0.5 (nearer)
// at pixel 0 to z = +0.5 at pixel 32: with `less`, the line shows where it is
// nearer, i.e. for pixels k < 16 (z = -0.5 + k / 32); at k = 16 the depths are
// equal and the first drawn stays.
TEST(Lines, DepthTestAgainstATriangle) {
  for (bool line_first : {false, true}) {
    Lines l(32, 16);
    const MeshHandle tri = l.mesh({{{-512, 768}, 0, 0, 0, 1}, {{1536, 768}, 0, 0, 0, 1}, {{-512, -1536}, 0, 0, 0, 1}},
                                  PrimitiveTopology::triangles);
    const MeshHandle line =
        l.mesh({{centre(0, 8), -0.5f, 1, 0, 0}, {centre(32, 8), 0.5f, 1, 0, 0}}, PrimitiveTopology::lines);
    MaterialDesc m = unlit(true);
    m.cull = CullMode::none;
    const MaterialHandle mat = l.material(m);
    if (line_first) l.render({{line, mat}, {tri, mat}});
    else l.render({{tri, mat}, {line, mat}});
    for (int k = 0; k < 32; ++k) {
      const bool line_visible = line_first ? k <= 16 : k < 16;
      EXPECT_EQ(l.at(k, 8), line_visible ? 0xFF0000u : 0x0000FFu) << "pixel " << k;
    }
    EXPECT_EQ(l.at(5, 7), 0x0000FFu);
  }
  // Without depth writes the line leaves the depth buffer as it was: a later far
  // triangle covers it.
  Lines l(32, 16);
  MaterialDesc no_write = unlit(true);
  no_write.depth_write = false;
  MaterialDesc m = unlit(true);
  m.cull = CullMode::none;
  const MeshHandle line =
      l.mesh({{centre(0, 8), -0.5f, 1, 0, 0}, {centre(32, 8), -0.5f, 1, 0, 0}}, PrimitiveTopology::lines);
  const MeshHandle tri =
      l.mesh({{{-512, 768}, 0.5f, 0, 0, 1}, {{1536, 768}, 0.5f, 0, 0, 1}, {{-512, -1536}, 0.5f, 0, 0, 1}},
             PrimitiveTopology::triangles);
  l.render({{line, l.material(no_write)}, {tri, l.material(m)}});
  EXPECT_EQ(l.at(10, 8), 0x0000FFu);
}

// ---- interpolation -------------------------------------------------------------

// Red from 0 at pixel 0's centre to 1 at pixel 255's: pixel k is at t = k / 255,
// so its linear red is exactly k / 255, stored as its sRGB encoding; the other way round the same, with the end pixels
// swapped. Depth starts at the first vertex's, exactly.
TEST(Lines, ColourAndDepthAreExactAtTheEnds) {
  for (bool backwards : {false, true}) {
    Lines l(256, 4);
    LineVertex a{centre(0, 1), -0.5f, 0, 0, 0}, b{centre(255, 1), 0.5f, 1, 0, 0};
    if (backwards) std::swap(a, b);
    l.render({{l.mesh({a, b}, PrimitiveTopology::lines), l.material(unlit(true))}});
    const int first = backwards ? 1 : 0, last = backwards ? 255 : 254;
    for (int k = first; k <= last; ++k) ASSERT_EQ(l.red(k, 1), std::lround(test::stored_level(k))) << "pixel " << k;
    EXPECT_EQ(l.depth_at(backwards ? 255 : 0, 1), backwards ? 3u << 30 : 1u << 30);  // (z + 1) / 2, 0.32
    for (int k = first; k <= last; ++k) {
      const double z = (-0.5 + double(k) / 255.0 + 1.0) / 2.0 * 4294967296.0;
      ASSERT_NEAR(double(l.depth_at(k, 1)), z, 16.0) << "pixel " << k;
    }
  }
}

// A line on the ground y = -1 from view depth 1 to 40, red from 0 to 1, seen
// through a 90-degree frustum: it runs straight down column 32 (x / -z fixed at
// 1.5 / 64), and the row whose centre ray meets the ground at depth d must show
// red (d - 1) / 39: perspective-correct, not linear on the screen.
TEST(Lines, ColourIsPerspectiveCorrect) {
  Lines l(64, 64);
  l.frame.camera.projection = frustum(0.1f, 100.0f);
  const float k = 1.5f / 64.0f;
  const float p[] = {k * 1.0f, -1, -1, k * 40.0f, -1, -40};
  const float c[] = {0, 1, 0, 1, 1, 1, 0, 1};  // green throughout, so every pixel drawn is lit
  MeshDesc d;
  d.positions = p;
  d.colors = c;
  d.vertex_count = 2;
  d.topology = PrimitiveTopology::lines;
  l.render({{*l.backend.create_mesh(d), l.material()}});
  int checked = 0;
  for (int y = 32; y < 64; ++y) {
    const double ndc_y = 1.0 - (y + 0.5) / 32.0;
    const double depth = 1.0 / -ndc_y;
    if (depth < 1.01 || depth > 39.99) continue;
    EXPECT_TRUE(test::stored_matches_linear(l.red(32, y), (depth - 1.0) / 39.0 * 255.0, 1.5))
        << "row " << y << " depth " << depth;
    ++checked;
  }
  EXPECT_GT(checked, 20);
  const PixelSet drawn = l.lit();
  EXPECT_EQ(drawn.size(), std::size_t(l.backend.stats().pixels_written));
  for (auto [x, y] : drawn) EXPECT_EQ(x, 32) << "row " << y;
}

TEST(Lines, FlatLinesTakeTheFirstVertexColour) {
  Lines l(32, 4);
  MaterialDesc m = unlit();
  m.shading = Shading::flat;
  l.render(
      {{l.mesh({{centre(0, 1), 0, 1, 0, 0}, {centre(31, 1), 0, 0, 0, 1}}, PrimitiveTopology::lines), l.material(m)}});
  for (int k = 0; k < 31; ++k) EXPECT_EQ(l.at(k, 1), 0xFF0000u) << k;
}

// Lit materials: lines and points without normals are drawn unlit (base colour x
// vertex colour), as glTF asks; with normals they are lit per vertex.
TEST(Lines, LightingIsPerVertex) {
  Lines l(16, 4);
  l.frame.lights.count = 1;
  l.frame.lights.lights[0] = {LightType::directional, {0.5f, 0.5f, 0.5f}, {0, 0, -1}};
  MaterialDesc lit;
  lit.base_color = {0.5f, 1, 1, 1};
  const std::vector<LineVertex> vs = {{centre(0, 1)}, {centre(15, 1)}};
  l.render({{l.mesh(vs, PrimitiveTopology::lines), l.material(lit)}});
  EXPECT_EQ(l.at(4, 1), 0xBCFFFFu) << "no normals: base colour x vertex colour, linear 0.5 stored as 188";

  const float p[] = {ndc_x(centre(0, 1).x, 16),  ndc_y(centre(0, 1).y, 4),  0,
                     ndc_x(centre(15, 1).x, 16), ndc_y(centre(15, 1).y, 4), 0};
  const float n[] = {0, 0, 1, 0, 0, 1};  // facing the light, which travels down -z
  MeshDesc d;
  d.positions = p;
  d.normals = n;
  d.vertex_count = 2;
  d.topology = PrimitiveTopology::lines;
  Lines with_normals(16, 4);
  with_normals.frame = l.frame;
  with_normals.render({{*with_normals.backend.create_mesh(d), with_normals.material(lit)}});
  EXPECT_EQ(with_normals.at(4, 1), 0x89BCBCu) << "lit: 0.5 x (0.5, 1, 1), linear 0.25 stored as 137";
}

// ---- points ------------------------------------------------------------------------

// Each point lands in the pixel whose area [16 p, 16 p + 16) holds it: centres,
// left and top edges (included), right and bottom edges (the next pixel's).
TEST(Points, LandInThePixelWhoseAreaHoldsThem) {
  struct Case {
    SubPixel p;
    std::int32_t px, py;
  };
  const Case cases[] = {
      {centre(3, 4), 3, 4},         {{16 * 5, 16 * 2 + 8}, 5, 2},      {{16 * 5 + 15, 16 * 2 + 8}, 5, 2},
      {{16 * 6 + 8, 16 * 7}, 6, 7}, {{16 * 6 + 8, 16 * 7 + 15}, 6, 7}, {{16 * 9, 16 * 9}, 9, 9},
      {{16 * 16 - 1, 0}, 15, 0},    {{0, 16 * 16 - 1}, 0, 15}};
  for (const Case& c : cases) {
    Lines l(16, 16);
    EXPECT_EQ(l.draw({{c.p}}, PrimitiveTopology::points), (PixelSet{{c.px, c.py}})) << c.p.x << "," << c.p.y;
    EXPECT_EQ(l.backend.stats().pixels_written, 1u);
  }
  // On the viewport's right or bottom edge (ndc +1 / -1), a point is outside it.
  Lines edge(16, 16);
  EXPECT_TRUE(edge.draw({{{16 * 16, 8}}, {{8, 16 * 16}}, {{-1, 8}}}, PrimitiveTopology::points).empty());
}

TEST(Points, DepthTestedColouredAndCountedPerPoint) {
  Lines l(16, 16);
  const MeshHandle points =
      l.mesh({{centre(2, 2), -0.5f, 1, 0, 0}, {centre(5, 5), 0.5f, 1, 0, 0}, {centre(9, 3), 0.9f, 0, 1, 0}},
             PrimitiveTopology::points);
  const MeshHandle wall = l.mesh({{{-256, 512}, 0, 0, 0, 1}, {{768, 512}, 0, 0, 0, 1}, {{-256, -768}, 0, 0, 0, 1}},
                                 PrimitiveTopology::triangles);
  MaterialDesc m = unlit(true);
  m.cull = CullMode::none;
  const MaterialHandle mat = l.material(m);
  l.render({{wall, mat}, {points, mat}});
  EXPECT_EQ(l.at(2, 2), 0xFF0000u) << "in front of the wall";
  EXPECT_EQ(l.at(5, 5), 0x0000FFu) << "behind the wall";
  EXPECT_EQ(l.at(9, 3), 0x0000FFu) << "behind the wall";
  EXPECT_EQ(l.backend.stats().pixels_written, 256u + 1u);
  EXPECT_EQ(l.backend.stats().triangles_submitted, 1u) << "points are not triangles";
  // Beyond the far plane (z > 1), a point is dropped.
  Lines far(8, 8);
  EXPECT_TRUE(far.draw({{centre(1, 1), 1.5f}, {centre(2, 2), -1.5f}}, PrimitiveTopology::points).empty());
  EXPECT_EQ(far.backend.stats().pixels_written, 0u);
}

TEST(Points, IndexedPointsAndADrawRange) {
  Lines l(16, 16);
  const MeshHandle m =
      l.mesh({{centre(1, 1)}, {centre(2, 2)}, {centre(3, 3)}}, PrimitiveTopology::points, {2, 0, 2, 1, 0});
  l.render_draws({{m, 1, 3, l.material()}});  // indices 0, 2, 1
  EXPECT_EQ(l.lit(), (PixelSet{{1, 1}, {2, 2}, {3, 3}}));
  EXPECT_EQ(l.backend.stats().pixels_written, 3u);
}

}  // namespace
}  // namespace facet::test
