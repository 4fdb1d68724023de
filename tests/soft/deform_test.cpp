// Skinning and morph targets on the software backend (backends/soft/deform.h),
// checked through the backend contract against meshes built already deformed:
// a quad skinned to one translating joint covers exactly the translated quad's
// pixels; two half weights land at the midpoint; a morph target of weight 1
// draws as the mesh with displaced positions and normals; weights past
// morph_weight_count are 0; skinned normals light as the rotated normal;
// every visibility mode, thread count and anti-aliased frame gives the same
// image; a recorded frame keeps what draw() was given; misuse is a FACET_CHECK
// failure or a create_mesh error; and the memory it holds is its formula's.
// Positions here are multiples of 1/64, so both builds deform them exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends/soft/deform_math.h"
#include "backends/soft/soft_backend.h"
#include "runtime/core/check.h"
#include "runtime/math/transform.h"
#include "tests/soft/deform_scene.h"

namespace facet {
namespace {

using soft::SoftBackend;
using soft::SoftBackendDesc;
using soft::Visibility;

constexpr std::int32_t size = 64;  // NDC unit = 32 pixels
using Image = std::vector<std::uint32_t>;

// A visibility mode, thread count and anti-aliasing to render in.
struct Mode {
  Visibility visibility = Visibility::full;
  std::uint32_t lines = 16, threads = 1;
  AntiAliasing aa = AntiAliasing::none;
};

const Mode every_mode[] = {{},
                           {Visibility::band, 5, 1},
                           {Visibility::band, 7, 2},
                           {Visibility::scanline, 3, 2},
                           {Visibility::scanline, 1, 1},
                           {Visibility::full, 16, 1, AntiAliasing::grid2x2},
                           {Visibility::band, 9, 2, AntiAliasing::grid2x2}};

std::string name_of(const Mode& m) {
  const char* v = m.visibility == Visibility::full ? "full" : m.visibility == Visibility::band ? "band" : "scanline";
  return std::string(v) + ":" + std::to_string(m.lines) + " threads " + std::to_string(m.threads) +
         (m.aa == AntiAliasing::none ? "" : " aa 2x2");
}

struct Sink {
  Image pixels = Image(size * size);
  static void flush(const soft::Band& band, void* user) {
    Image& to = static_cast<Sink*>(user)->pixels;
    for (std::int32_t y = 0; y < band.lines; ++y)
      std::memcpy(&to[std::size_t(band.y + y) * size + band.x], band.pixels + std::int64_t(y) * band.stride_bytes,
                  std::size_t(band.width) * 4);
  }
};

SoftBackendDesc desc_of(const Mode& m, Sink& sink) {
  SoftBackendDesc d;
  d.visibility = m.visibility;
  d.band_lines = m.lines;
  d.threads = m.threads;
  d.flush = &Sink::flush;
  d.flush_user = &sink;
  return d;
}

// One frame into a size x size XRGB8888 image: draws(backend) between
// begin_frame and end_frame, after make(backend) has created what it draws.
template <class Draws>
Image render(const Mode& m, const FrameDesc& frame, Draws&& draws) {
  Sink sink;
  SoftBackend backend(desc_of(m, sink));
  auto draw = draws(backend);
  RenderTarget target;
  target.color = {m.visibility == Visibility::full ? sink.pixels.data() : nullptr, 0, size, size,
                  PixelFormat::xrgb8888};
  FrameDesc f = frame;
  f.anti_aliasing = m.aa;
  EXPECT_TRUE(backend.begin_frame(target, f).ok());
  draw();
  const Status s = backend.end_frame();
  EXPECT_TRUE(s.ok()) << s.message();
  return sink.pixels;
}

// A grid of (n x n) quads over [x0, x1] x [y0, y1] at z, each vertex with a
// normal and a colour; optionally skinned to joints and morphed.
struct Grid {
  int n = 1;
  std::vector<float> positions, normals, colors, weights;
  std::vector<std::uint16_t> joints, indices;
  std::vector<std::vector<float>> displaced, displaced_normals;
  std::vector<MorphTargetDesc> targets;

  Grid(int quads, float x0, float y0, float x1, float y1, float z = 0.0f) : n(quads) {
    for (int r = 0; r <= n; ++r)
      for (int c = 0; c <= n; ++c) {
        const float x = x0 + (x1 - x0) * float(c) / float(n), y = y0 + (y1 - y0) * float(r) / float(n);
        positions.insert(positions.end(), {x, y, z});
        normals.insert(normals.end(), {0, 0, 1});
        colors.insert(colors.end(), {0.25f + 0.5f * float(c) / float(n), 0.75f, 0.75f - 0.5f * float(r) / float(n), 1});
      }
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const auto at = [&](int cc, int rr) { return std::uint16_t(rr * (n + 1) + cc); };
        indices.insert(indices.end(),
                       {at(c, r), at(c + 1, r), at(c + 1, r + 1), at(c, r), at(c + 1, r + 1), at(c, r + 1)});
      }
  }
  std::uint32_t vertices() const { return std::uint32_t(positions.size() / 3); }
  // Every vertex on joints a and b with weights wa, wb (the others 0, on joints out of range).
  void skin(std::uint16_t a, float wa, std::uint16_t b = 9, float wb = 0.0f) {
    for (std::uint32_t v = 0; v < vertices(); ++v) {
      joints.insert(joints.end(), {a, b, 500, 65535});
      weights.insert(weights.end(), {wa, wb, 0, 0});
    }
  }
  // A target displacing vertex v's position by dp(v) and normal by dn(v).
  template <class P, class N>
  void add_target(P dp, N dn) {
    displaced.emplace_back(), displaced_normals.emplace_back();
    for (std::uint32_t v = 0; v < vertices(); ++v) {
      const glm::vec3 p = dp(v), d = dn(v);
      displaced.back().insert(displaced.back().end(), {p.x, p.y, p.z});
      displaced_normals.back().insert(displaced_normals.back().end(), {d.x, d.y, d.z});
    }
  }
  MeshDesc desc(bool with_normals = true, std::uint32_t joint_count = 2) {
    targets.clear();
    for (std::size_t t = 0; t < displaced.size(); ++t)
      targets.push_back({displaced[t].data(), displaced_normals[t].data()});
    MeshDesc d;
    d.positions = positions.data();
    d.normals = with_normals ? normals.data() : nullptr;
    d.colors = colors.data();
    d.vertex_count = vertices();
    d.indices16 = indices.data();
    d.index_count = std::uint32_t(indices.size());
    if (!joints.empty()) d.joints = joints.data(), d.weights = weights.data(), d.joint_count = joint_count;
    d.morph_targets = targets.data();
    d.morph_target_count = std::uint32_t(targets.size());
    return d;
  }
  // This grid with target t (weight 1) applied: positions p + dp, normals n + dn, in float.
  Grid applied(std::size_t t) const {
    Grid g = *this;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      g.positions[i] = positions[i] + displaced[t][i];
      g.normals[i] = normals[i] + displaced_normals[t][i];
    }
    g.displaced.clear(), g.displaced_normals.clear(), g.joints.clear(), g.weights.clear();
    return g;
  }
};

MaterialDesc unlit_material() {
  MaterialDesc m;
  m.unlit = true;
  m.cull = CullMode::none;
  m.depth_test = false;
  return m;
}

// A material lit per vertex with a highlight, or flat.
MaterialDesc lit(Shading shading) {
  MaterialDesc m;
  m.cull = CullMode::none;
  m.shading = shading;
  m.specular = {0.4f, 0.4f, 0.4f};
  m.shininess = 16;
  return m;
}

FrameDesc identity_frame() { return {}; }

// A perspective camera looking at the origin from z = 2.5, a directional light
// from the upper left and some ambient light.
FrameDesc lit_frame() {
  FrameDesc f;
  f.camera.projection = math::perspective(0.9f, 1.0f, 0.5f, 10.0f);
  f.camera.view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2.5f));
  f.lights.count = 2;
  f.lights.lights[0].direction = {0.5f, -0.6f, -1};
  f.lights.lights[1].type = LightType::ambient;
  f.lights.lights[1].color = {0.1f, 0.1f, 0.1f};
  return f;
}

// A draws() for render: creates the mesh and material, draws it once with `draw`'s deformation.
auto one_draw(MeshDesc mesh, MaterialDesc material, DrawDesc draw = {}) {
  return [=](SoftBackend& backend) {
    DrawDesc d = draw;
    d.mesh = *backend.create_mesh(mesh);
    d.material = *backend.create_material(material);
    return [&backend, d] { backend.draw(d); };
  };
}

glm::mat4 translation(float x, float y, float z = 0.0f) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)); }

TEST(Skinning, OneTranslatingJointCoversExactlyTheTranslatedQuad) {
  Grid quad(1, -0.5f, -0.5f, 0.25f, 0.5f);
  quad.skin(0, 1.0f);
  const glm::mat4 joint = translation(0.25f, -0.125f);  // 8 pixels right, 4 down
  DrawDesc draw;
  draw.joint_matrices = &joint;
  const Grid moved(1, -0.25f, -0.625f, 0.5f, 0.375f);
  for (const Mode& m : every_mode) {
    const Image skinned = render(m, identity_frame(), one_draw(quad.desc(true, 1), unlit_material(), draw));
    // Pixels [24, 48) x rows [20, 52): the edges lie on pixel boundaries.
    int covered = 0;
    for (std::int32_t y = 0; y < size; ++y)
      for (std::int32_t x = 0; x < size; ++x) {
        const bool inside = x >= 24 && x < 48 && y >= 20 && y < 52;
        const std::uint32_t pixel = skinned[std::size_t(y) * size + x] & 0xFFFFFF;
        EXPECT_EQ(pixel != 0, inside) << name_of(m) << " at " << x << ", " << y;
        covered += pixel != 0;
      }
    EXPECT_EQ(covered, 24 * 32) << name_of(m);
    Grid plain = moved;
    EXPECT_EQ(skinned, render(m, identity_frame(), one_draw(plain.desc(), unlit_material()))) << name_of(m);
  }
}

TEST(Skinning, TwoHalfWeightsLandAtTheMidpoint) {
  Grid quad(2, -0.5f, -0.25f, 0.5f, 0.5f);
  quad.skin(0, 0.5f, 1, 0.5f);
  const glm::mat4 joints[2] = {translation(0.25f, 0.0f), translation(-0.5f, 0.25f)};
  DrawDesc draw;
  draw.joint_matrices = joints;
  Grid midpoint(2, -0.625f, -0.125f, 0.375f, 0.625f);
  for (const Mode& m : every_mode) {
    const Image skinned = render(m, lit_frame(), one_draw(quad.desc(), lit(Shading::gouraud), draw));
    EXPECT_EQ(skinned, render(m, lit_frame(), one_draw(midpoint.desc(), lit(Shading::gouraud)))) << name_of(m);
  }
}

// dp and dn of the morph tests: multiples of 1/64, so p + 1 x dp is exact.
glm::vec3 bulge(std::uint32_t v) { return {0.0f, float(v % 3) / 64.0f, float(v % 5) * 3.0f / 64.0f}; }
glm::vec3 tilt(std::uint32_t v) { return {float(v % 4) / 8.0f - 0.1875f, 0.0f, -0.25f}; }
glm::vec3 shift(std::uint32_t v) { return {0.25f, float(v % 2) / 16.0f, 0.0f}; }

// The images of a morphed draw and of the mesh built with the displaced
// attributes: the same in the float build. In the fixed build flat faces
// differ where the face normal (from the deformed positions, in fixed point,
// rather than from the given ones in float at create_mesh) rounds otherwise.
void expect_same_image(const Image& morphed, const Image& displaced, bool face_normals, const std::string& what) {
  if (!real_is_fixed || !face_normals) {
    EXPECT_EQ(morphed, displaced) << what;
    return;
  }
  int largest = 0;
  for (std::size_t i = 0; i < morphed.size(); ++i)
    for (int shift_bits : {0, 8, 16})
      largest = std::max(largest,
                         std::abs(int((morphed[i] >> shift_bits) & 0xFF) - int((displaced[i] >> shift_bits) & 0xFF)));
  EXPECT_LE(largest, 1) << what;
}

TEST(Morphing, WeightOneDrawsAsTheDisplacedMesh) {
  Grid grid(4, -0.75f, -0.75f, 0.75f, 0.75f);
  grid.add_target(bulge, tilt);
  const float weight = 1.0f;
  DrawDesc draw;
  draw.morph_weights = &weight;
  draw.morph_weight_count = 1;
  Grid displaced = grid.applied(0);
  for (const Shading shading : {Shading::gouraud, Shading::flat, Shading::phong})
    for (const bool normals : {true, false})
      for (const Mode& m : {every_mode[0], every_mode[2], every_mode[3]}) {
        const std::string what = name_of(m) + (normals ? " with normals, shading " : " without normals, shading ") +
                                 std::to_string(int(shading));
        const Image morphed = render(m, lit_frame(), one_draw(grid.desc(normals), lit(shading), draw));
        const Image reference = render(m, lit_frame(), one_draw(displaced.desc(normals), lit(shading)));
        expect_same_image(morphed, reference, shading == Shading::flat || !normals, what);
        EXPECT_NE(morphed, render(m, lit_frame(), one_draw(grid.desc(normals), lit(shading)))) << what << ": it moved";
      }
}

TEST(Morphing, WeightsPastTheCountAreZero) {
  Grid grid(3, -0.5f, -0.5f, 0.5f, 0.5f);
  grid.add_target(bulge, tilt);
  grid.add_target(shift, tilt);
  Grid first = grid.applied(0);
  const float weights[2] = {1.0f, 1.0f};
  DrawDesc draw;
  draw.morph_weights = weights;
  draw.morph_weight_count = 1;  // the second weight is not the draw's
  for (const Mode& m : {every_mode[0], every_mode[1]}) {
    EXPECT_EQ(render(m, lit_frame(), one_draw(grid.desc(), lit(Shading::gouraud), draw)),
              render(m, lit_frame(), one_draw(first.desc(), lit(Shading::gouraud))))
        << name_of(m);
    Grid base = grid;
    base.displaced.clear(), base.displaced_normals.clear();
    const Image plain = render(m, lit_frame(), one_draw(base.desc(), lit(Shading::flat)));
    EXPECT_EQ(render(m, lit_frame(), one_draw(grid.desc(), lit(Shading::flat))), plain)
        << name_of(m) << ": no weights, the base mesh (its own face normals, bit for bit)";
    DrawDesc zero;
    const float zeros[2] = {0.0f, 0.0f};
    zero.morph_weights = zeros;
    zero.morph_weight_count = 2;
    EXPECT_EQ(render(m, lit_frame(), one_draw(grid.desc(), lit(Shading::flat), zero)), plain) << name_of(m);
  }
}

// p'' = R p as deform_math.h orders it in float: ((r0 x + r3 y) + r6 z) + t.
glm::vec3 times(const glm::mat4& m, const glm::vec3& p, bool translate) {
  glm::vec3 out;
  for (int r = 0; r < 3; ++r) {
    out[r] = (m[0][r] * p.x + m[1][r] * p.y) + m[2][r] * p.z;
    if (translate) out[r] = out[r] + m[3][r];
  }
  return out;
}

TEST(Skinning, NormalsLightAsTheRotatedNormal) {
  Grid grid(3, -0.5f, -0.5f, 0.5f, 0.5f);
  grid.skin(1, 1.0f);
  const glm::mat4 joints[2] = {translation(9, 9, 9), translation(0, 0, 0.25f) * math::rotate(0.8f, {0.3f, 1, 0.2f})};
  DrawDesc draw;
  draw.joint_matrices = joints;
  Grid rotated = grid;
  rotated.joints.clear(), rotated.weights.clear();
  for (std::uint32_t v = 0; v < grid.vertices(); ++v) {
    const glm::vec3 p =
        times(joints[1], {grid.positions[3 * v], grid.positions[3 * v + 1], grid.positions[3 * v + 2]}, true);
    const glm::vec3 n = times(joints[1], {0, 0, 1}, false);
    for (int k = 0; k < 3; ++k) rotated.positions[3 * v + k] = p[k], rotated.normals[3 * v + k] = n[k];
  }
  for (const Shading shading : {Shading::gouraud, Shading::phong, Shading::flat}) {
    const Image skinned = render({}, lit_frame(), one_draw(grid.desc(), lit(shading), draw));
    const Image reference = render({}, lit_frame(), one_draw(rotated.desc(), lit(shading)));
    const std::size_t centre = std::size_t(size / 2) * size + size / 2;
    EXPECT_NE(skinned[centre] & 0xFFFFFF, 0u) << "the quad covers the centre";
    if (!real_is_fixed) {
      EXPECT_EQ(skinned, reference) << "shading " << int(shading);
    } else {  // the rotated positions differ by a step: compare the inside, colour by colour
      for (std::int32_t y = size / 2 - 6; y < size / 2 + 6; ++y)
        for (std::int32_t x = size / 2 - 6; x < size / 2 + 6; ++x)
          for (int bits : {0, 8, 16}) {
            const int a = int((skinned[std::size_t(y) * size + x] >> bits) & 0xFF);
            const int b = int((reference[std::size_t(y) * size + x] >> bits) & 0xFF);
            EXPECT_LE(std::abs(a - b), 1) << "shading " << int(shading) << " at " << x << ", " << y;
          }
    }
    Grid unturned = grid;  // the positions turned, the normal not: lit otherwise
    unturned.joints.clear(), unturned.weights.clear();
    unturned.positions = rotated.positions;
    if (shading != Shading::flat) {
      EXPECT_NE(render({}, lit_frame(), one_draw(unturned.desc(), lit(shading)))[centre], skinned[centre]);
    }
  }
}

// The scene of skinned, morphed, lit, flat and line draws, in two poses a frame.
Image scene_image(const Mode& m, int f) {
  Sink sink;
  SoftBackend backend(desc_of(m, sink));
  test::DeformScene scene(backend);
  RenderTarget target;
  target.color = {m.visibility == Visibility::full ? sink.pixels.data() : nullptr, 0, size, size,
                  PixelFormat::xrgb8888};
  FrameDesc frame = scene.frame();
  frame.anti_aliasing = m.aa;
  EXPECT_TRUE(backend.begin_frame(target, frame).ok());
  scene.draw(f);
  EXPECT_TRUE(backend.end_frame().ok());
  return sink.pixels;
}

TEST(Deformation, EveryModeGivesTheSameImage) {
  for (int f : {0, 3, 7}) {
    const Image full = scene_image({}, f);
    const Image full_aa = scene_image(every_mode[5], f);
    for (const Mode& m : every_mode)
      EXPECT_EQ(scene_image(m, f), m.aa == AntiAliasing::none ? full : full_aa) << name_of(m) << ", frame " << f;
    const std::size_t background = std::size_t(std::count(full.begin(), full.end(), full[0]));
    EXPECT_LT(background, full.size() * 3 / 4) << "the arms were drawn";
  }
}

// A recorded frame deforms at draw(): what the joint and weight arrays hold
// afterwards, until end_frame, does not reach the image.
TEST(Deformation, RecordedFramesKeepWhatDrawWasGiven) {
  Grid grid(2, -0.5f, -0.5f, 0.5f, 0.5f);
  grid.skin(0, 0.75f, 1, 0.25f);
  grid.add_target(bulge, tilt);
  glm::mat4 joints[2] = {translation(0.125f, 0), math::rotate(0.3f, {0, 0, 1})};
  float weight = 0.5f;
  DrawDesc draw;
  draw.joint_matrices = joints;
  draw.morph_weights = &weight;
  draw.morph_weight_count = 1;
  for (const Mode& m : {every_mode[1], every_mode[3], every_mode[5]}) {
    const glm::mat4 saved[2] = {joints[0], joints[1]};
    const Image reference = render(m, lit_frame(), one_draw(grid.desc(), lit(Shading::gouraud), draw));
    const Image recorded = render(m, lit_frame(), [&](SoftBackend& backend) {
      DrawDesc d = draw;
      d.mesh = *backend.create_mesh(grid.desc());
      d.material = *backend.create_material(lit(Shading::gouraud));
      return [&backend, d, &joints, &weight] {
        backend.draw(d);
        joints[0] = joints[1] = glm::mat4(std::numeric_limits<float>::quiet_NaN());
        weight = 100.0f;
      };
    });
    joints[0] = saved[0], joints[1] = saved[1], weight = 0.5f;
    EXPECT_EQ(recorded, reference) << name_of(m);
    DrawDesc unmorphed;
    unmorphed.joint_matrices = joints;
    EXPECT_NE(recorded, render(m, lit_frame(), one_draw(grid.desc(), lit(Shading::gouraud), unmorphed)))
        << name_of(m) << ": the weight was drawn";
  }
}

// ---- misuse ------------------------------------------------------------------

struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void throwing_check_handler(const char*, const char* message, const char*, int) {
  throw CheckFailure(message);
}

// Drawing a skinned mesh without joint matrices, or with more morph weights
// than targets, is the caller's bug: FACET_CHECK (the codebase tests those
// with a throwing handler rather than death tests).
TEST(Deformation, DrawsWithoutWhatTheMeshNeedsAreCheckedCallersBugs) {
  for (const Mode& m : {every_mode[0], every_mode[1]}) {
    Sink sink;
    SoftBackend backend(desc_of(m, sink));
    Grid grid(1, -0.5f, -0.5f, 0.5f, 0.5f);
    grid.skin(0, 1.0f);
    grid.add_target(bulge, tilt);
    DrawDesc d;
    d.mesh = *backend.create_mesh(grid.desc());
    d.material = *backend.create_material(lit(Shading::gouraud));
    RenderTarget target;
    target.color = {m.visibility == Visibility::full ? sink.pixels.data() : nullptr, 0, size, size,
                    PixelFormat::xrgb8888};
    ASSERT_TRUE(backend.begin_frame(target, lit_frame()).ok());
    const CheckHandler previous = set_check_handler(throwing_check_handler);
    EXPECT_THROW(backend.draw(d), CheckFailure) << "a skinned mesh without joint matrices";
    const glm::mat4 joints[2] = {glm::mat4(1.0f), glm::mat4(1.0f)};
    d.joint_matrices = joints;
    const float weights[2] = {1, 1};
    d.morph_weights = weights;
    d.morph_weight_count = 2;
    EXPECT_THROW(backend.draw(d), CheckFailure) << "two weights for one target";
    d.morph_weights = nullptr;
    d.morph_weight_count = 1;
    EXPECT_THROW(backend.draw(d), CheckFailure) << "a weight count without weights";
    d.morph_weights = weights;
    EXPECT_NO_THROW(backend.draw(d));
    set_check_handler(previous);
    EXPECT_TRUE(backend.end_frame().ok());
    EXPECT_EQ(backend.stats().draws, 1u);
  }
}

TEST(Deformation, CreateMeshRefusesBadSkinsAndTargets) {
  SoftBackend backend;
  Grid grid(1, -0.5f, -0.5f, 0.5f, 0.5f);
  grid.skin(0, 1.0f);
  EXPECT_TRUE(backend.create_mesh(grid.desc(true, 1)).ok()) << "joints out of range with weight 0";
  EXPECT_EQ(backend.create_mesh(grid.desc(true, 0)).code(), ErrorCode::out_of_range) << "joint_count 0";
  EXPECT_EQ(backend.create_mesh(grid.desc(true, max_mesh_joints + 1)).code(), ErrorCode::out_of_range);
  Grid bad = grid;
  bad.joints[4] = 1;  // vertex 1's weight-1 joint, with joint_count 1
  EXPECT_EQ(backend.create_mesh(bad.desc(true, 1)).code(), ErrorCode::out_of_range);
  for (const float w : {-0.25f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    bad = grid;
    bad.weights[5] = w;
    EXPECT_EQ(backend.create_mesh(bad.desc(true, 1)).code(), ErrorCode::invalid_argument) << w;
  }
  MeshDesc half = grid.desc(true, 1);
  half.weights = nullptr;
  EXPECT_EQ(backend.create_mesh(half).code(), ErrorCode::invalid_argument) << "joints without weights";
  for (const float second : {0.0f, 0.75f}) {  // weights summing to 2 or more: outside the fixed build's Q2.30
    bad = grid;
    bad.weights[0] = second == 0.0f ? 2.5f : 1.5f;
    bad.weights[1] = second;
    const Result<MeshHandle> heavy = backend.create_mesh(bad.desc(true, 10));
    EXPECT_EQ(heavy.ok(), !real_is_fixed) << second;
    if (real_is_fixed) {
      EXPECT_EQ(heavy.code(), ErrorCode::out_of_range);
    }
  }

  Grid morphed(1, -0.5f, -0.5f, 0.5f, 0.5f);
  morphed.add_target(bulge, tilt);
  morphed.displaced[0][4] = 40000.0f;  // outside Q16.16
  const Result<MeshHandle> far = backend.create_mesh(morphed.desc());
  EXPECT_EQ(far.ok(), !real_is_fixed);
  if (real_is_fixed) {
    EXPECT_NE(far.error().message.find("morph target 0"), std::string::npos) << far.error().message;
  }
  morphed.displaced[0][4] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(backend.create_mesh(morphed.desc()).code(), ErrorCode::invalid_argument);
  MeshDesc many = morphed.desc();
  many.morph_target_count = max_morph_targets + 1;
  EXPECT_EQ(backend.create_mesh(many).code(), ErrorCode::out_of_range);
}

// ---- memory ------------------------------------------------------------------

// docs/MEMORY.md's deform term: (V_d + D) x 2 x sizeof(rvec3) + J x
// sizeof(JointMatrix), and 4 bytes a recorded draw in the draw list.
TEST(Deformation, MemoryIsItsFormula) {
  const std::size_t per_vertex = 2 * sizeof(rvec3), per_joint = sizeof(soft::JointMatrix);
  {
    SoftBackend full;
    EXPECT_EQ(full.memory().deform, 0u) << "nothing deforms yet";
    test::DeformScene scene(full);
    EXPECT_EQ(full.memory().deform, scene.arm_vertices() * per_vertex + test::DeformScene::joints * per_joint)
        << "full mode: the largest deformable mesh's scratch";
  }
  Sink sink;
  Mode band{Visibility::band, 8, 2};
  SoftBackendDesc desc = desc_of(band, sink);
  desc.max_deformed_vertices = 1000;
  desc.max_draws = 10;
  SoftBackend banded(desc);
  test::DeformScene scene(banded);
  RenderTarget target;
  target.color = {nullptr, 0, size, size, PixelFormat::xrgb8888};
  for (int f = 0; f < 2; ++f) {
    ASSERT_TRUE(banded.begin_frame(target, scene.frame()).ok());
    scene.draw(f);
    ASSERT_TRUE(banded.end_frame().ok());
    const soft::SoftMemory m = banded.memory();
    EXPECT_EQ(m.deform, 1000 * per_vertex + test::DeformScene::joints * per_joint) << "band mode: the arena reserved";
    EXPECT_EQ(m.draws, 10 * (sizeof(DrawDesc) + 12)) << "a draw, its rows and its run of the arena";
    EXPECT_EQ(m.total(), m.color + m.depth + m.vertices + m.triangles + m.tiles + m.ids + m.samples + m.draws +
                             m.pipeline + m.deform);
  }
}

TEST(Deformation, ARecordedFrameDeformingMoreThanItsRoomFails) {
  Sink sink;
  for (const std::uint32_t room : {0u, 1u, 2u}) {
    SoftBackendDesc desc = desc_of({Visibility::band, 8, 1}, sink);
    SoftBackend probe(desc);
    const test::DeformScene probe_scene(probe);
    const std::uint32_t needed = probe_scene.deformed_vertices();
    desc.max_deformed_vertices = room == 0 ? 0 : room == 1 ? needed - 1 : needed;
    SoftBackend banded(desc);
    test::DeformScene scene(banded);
    RenderTarget target;
    target.color = {nullptr, 0, size, size, PixelFormat::xrgb8888};
    ASSERT_TRUE(banded.begin_frame(target, scene.frame()).ok());
    scene.draw(0);
    const Status s = banded.end_frame();
    if (room == 1) {
      EXPECT_EQ(s.code(), ErrorCode::out_of_memory);
      EXPECT_NE(s.message().find("max_deformed_vertices"), std::string::npos) << s.message();
    } else {
      EXPECT_TRUE(s.ok()) << s.message();
      EXPECT_GE(banded.memory().deform, needed * 2 * sizeof(rvec3)) << "room " << room;
    }
  }
}

}  // namespace
}  // namespace facet
