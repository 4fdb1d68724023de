// Dynamic meshes (MeshDesc::dynamic, Backend::update_mesh) on the software
// backend: an update moves, recolours and re-textures exactly the vertices it
// gives, pixel for pixel, and the rest keep what they had; a refused update
// (over the capacity, a mesh that is not dynamic) changes nothing; an update
// inside a frame is a caller's bug; and after an update every visibility mode
// gives the bytes of a mesh created with the updated contents, lit faces and
// the rows a band mode skips by included. Allocation: allocation_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "backends/soft/soft_backend.h"
#include "runtime/core/check.h"
#include "runtime/math/real.h"

namespace facet {
namespace {

using soft::SoftBackend;
using soft::SoftBackendDesc;
using soft::Visibility;

// 32 x 32 pixels under the identity camera: NDC x = px / 16 - 1, y = 1 - py / 16,
// exact on the 28.4 grid, so a quad with pixel-aligned corners covers exactly
// its pixels (their centres are never on an edge).
constexpr std::int32_t size = 32;
constexpr std::uint32_t clear_pixel = 0xFF000000u;  // XRGB8888 of the clear colour (black)
constexpr std::uint32_t red = 0xFFFF0000u, green = 0xFF00FF00u, blue = 0xFF0000FFu, white = 0xFFFFFFFFu;

// Pixels [x0, x1) x [y0, y1), rows down.
struct PixelRect {
  std::int32_t x0, y0, x1, y1;
};

glm::vec4 linear_of(std::uint32_t xrgb) {
  // 0 and 255 only: linear 0 and 1 encode to them exactly.
  return {float((xrgb >> 16) & 0xFF) / 255.0f, float((xrgb >> 8) & 0xFF) / 255.0f, float(xrgb & 0xFF) / 255.0f, 1.0f};
}

// Quads of 4 vertices each (bottom left, bottom right, top right, top left:
// counter-clockwise in NDC), indices 0 1 2 0 2 3 a quad, and the arrays an
// update reads.
struct Quads {
  std::uint32_t count;
  std::vector<float> positions, colors, texcoords;
  std::vector<std::uint16_t> indices;

  explicit Quads(std::uint32_t n) : count(n), positions(12 * n, 0.0f), colors(16 * n, 1.0f), texcoords(8 * n, 0.0f) {
    for (std::uint16_t q = 0; q < n; ++q)
      for (std::uint16_t i : {0, 1, 2, 0, 2, 3}) indices.push_back(std::uint16_t(4 * q + i));
  }
  std::uint32_t vertices() const { return 4 * count; }
  void place(std::uint32_t q, PixelRect r, float z = 0.0f) {
    const float left = float(r.x0) / 16 - 1, right = float(r.x1) / 16 - 1;
    const float top = 1 - float(r.y0) / 16, bottom = 1 - float(r.y1) / 16;
    const float v[12] = {left, bottom, z, right, bottom, z, right, top, z, left, top, z};
    std::copy(v, v + 12, positions.begin() + 12 * q);
  }
  void paint(std::uint32_t q, glm::vec4 c) {
    for (std::uint32_t v = 0; v < 4; ++v) std::copy(&c.x, &c.x + 4, colors.begin() + 16 * q + 4 * v);
  }
  void map(std::uint32_t q, float u, float v) {
    for (std::uint32_t k = 0; k < 4; ++k) texcoords[8 * q + 2 * k] = u, texcoords[8 * q + 2 * k + 1] = v;
  }
  MeshDesc desc(bool dynamic = true) const {
    MeshDesc d;
    d.positions = positions.data();
    d.colors = colors.data();
    d.texcoords = texcoords.data();
    d.vertex_count = vertices();
    d.indices16 = indices.data();
    d.index_count = std::uint32_t(indices.size());
    d.label = "sparks";
    d.dynamic = dynamic;
    return d;
  }
  MeshUpdateDesc update(std::uint32_t vertices) const {
    MeshUpdateDesc u;
    u.positions = positions.data();
    u.colors = colors.data();
    u.texcoords = texcoords.data();
    u.vertex_count = vertices;
    return u;
  }
};

// Where the frames go: a full-mode frame's target, or the bands' copies.
struct Output {
  std::vector<std::uint32_t> pixels = std::vector<std::uint32_t>(size * size);

  static void flush(const soft::Band& band, void* user) {
    auto& out = *static_cast<Output*>(user);
    for (std::int32_t y = 0; y < band.lines; ++y)
      std::memcpy(&out.pixels[std::size_t(band.y + y) * size + std::size_t(band.x)],
                  band.pixels + std::int64_t(y) * band.stride_bytes, std::size_t(band.width) * 4);
  }
};

SoftBackendDesc desc_of(Visibility mode, Output& out) {
  SoftBackendDesc d;
  d.visibility = mode;
  d.band_lines = 5;  // bands that do not divide the image
  d.threads = 2;
  d.flush = &Output::flush;
  d.flush_user = &out;
  return d;
}

RenderTarget target_of(SoftBackend& backend, Output& out) {
  RenderTarget t;
  const bool full = backend.visibility() == Visibility::full;
  t.color = {full ? out.pixels.data() : nullptr, size * 4, size, size, PixelFormat::xrgb8888};
  return t;
}

std::vector<std::uint32_t> render(SoftBackend& backend, Output& out, const FrameDesc& frame,
                                  std::initializer_list<DrawDesc> draws) {
  std::fill(out.pixels.begin(), out.pixels.end(), 0x12345678u);  // nothing left from the frame before
  EXPECT_TRUE(backend.begin_frame(target_of(backend, out), frame).ok());
  for (const DrawDesc& d : draws) backend.draw(d);
  const Status ended = backend.end_frame();
  EXPECT_TRUE(ended.ok()) << ended.message();
  return out.pixels;
}

// The clear colour with each rect painted over it, later ones on top.
std::vector<std::uint32_t> picture(std::initializer_list<std::pair<PixelRect, std::uint32_t>> rects) {
  std::vector<std::uint32_t> p(size * size, clear_pixel);
  for (const auto& [r, c] : rects)
    for (std::int32_t y = r.y0; y < r.y1; ++y)
      for (std::int32_t x = r.x0; x < r.x1; ++x) p[std::size_t(y) * size + std::size_t(x)] = c;
  return p;
}

MaterialDesc unlit() {
  MaterialDesc m;
  m.unlit = true;
  m.cull = CullMode::none;
  m.depth_test = m.depth_write = false;
  return m;
}

DrawDesc draw_of(MeshHandle mesh, MaterialHandle material, std::uint32_t index_count = 0) {
  DrawDesc d;
  d.mesh = mesh;
  d.material = material;
  d.index_count = index_count;
  return d;
}

constexpr PixelRect a = {2, 3, 9, 7}, b = {20, 4, 27, 13}, c = {5, 18, 16, 29};

TEST(DynamicMesh, AnUpdateRewritesExactlyTheVerticesItGives) {
  Output out;
  SoftBackend backend(desc_of(Visibility::full, out));
  Quads quads(3);  // the third stays all zero: degenerate, no pixel
  quads.place(0, a);
  quads.paint(0, linear_of(red));
  quads.place(1, b);
  quads.paint(1, linear_of(green));
  const MeshHandle mesh = *backend.create_mesh(quads.desc());
  const MaterialHandle material = *backend.create_material(unlit());
  const DrawDesc live = draw_of(mesh, material, 12);  // the first two quads
  EXPECT_EQ(render(backend, out, {}, {live}), picture({{a, red}, {b, green}}));

  // The first quad moved and turned blue; the second keeps what it had.
  quads.place(0, c);
  quads.paint(0, linear_of(blue));
  quads.place(1, a);  // not part of the update
  ASSERT_TRUE(backend.update_mesh(mesh, quads.update(4)).ok());
  EXPECT_EQ(render(backend, out, {}, {live}), picture({{c, blue}, {b, green}}));

  // Colours alone: the positions stay where the last update put them.
  quads.paint(0, linear_of(white));
  quads.paint(1, linear_of(red));
  MeshUpdateDesc colours = quads.update(8);
  colours.positions = colours.texcoords = nullptr;
  ASSERT_TRUE(backend.update_mesh(mesh, colours).ok());
  EXPECT_EQ(render(backend, out, {}, {live}), picture({{c, white}, {b, red}}));
}

TEST(DynamicMesh, TexcoordUpdatesPickOtherTexels) {
  Output out;
  SoftBackend backend(desc_of(Visibility::full, out));
  const std::uint8_t texels[8] = {255, 0, 0, 255, 0, 0, 255, 255};  // red | blue
  TextureDesc texture;
  texture.pixels = texels;
  texture.width = 2;
  texture.height = 1;
  MaterialDesc textured = unlit();
  textured.base_color_texture = *backend.create_texture(texture);
  Quads quads(1);
  quads.place(0, b);
  quads.map(0, 0.25f, 0.5f);
  const DrawDesc d = draw_of(*backend.create_mesh(quads.desc()), *backend.create_material(textured));
  EXPECT_EQ(render(backend, out, {}, {d}), picture({{b, red}}));
  quads.map(0, 0.75f, 0.5f);
  MeshUpdateDesc uv = quads.update(4);
  uv.positions = uv.colors = nullptr;
  ASSERT_TRUE(backend.update_mesh(d.mesh, uv).ok());
  EXPECT_EQ(render(backend, out, {}, {d}), picture({{b, blue}}));
}

TEST(DynamicMesh, ColoursAndTexcoordsNotGivenAtCreationAreStoredAndUpdated) {
  Output out;
  SoftBackend backend(desc_of(Visibility::full, out));
  Quads quads(1);
  MeshDesc bare = quads.desc();
  bare.positions = bare.colors = bare.texcoords = nullptr;  // all zero, white, (0, 0)
  const DrawDesc d = draw_of(*backend.create_mesh(bare), *backend.create_material(unlit()));
  EXPECT_EQ(render(backend, out, {}, {d}), picture({})) << "all at the origin: nothing drawn";
  quads.place(0, a);
  MeshUpdateDesc moved = quads.update(4);
  moved.colors = moved.texcoords = nullptr;
  ASSERT_TRUE(backend.update_mesh(d.mesh, moved).ok());
  EXPECT_EQ(render(backend, out, {}, {d}), picture({{a, white}}));
  quads.paint(0, linear_of(green));
  ASSERT_TRUE(backend.update_mesh(d.mesh, quads.update(4)).ok());
  EXPECT_EQ(render(backend, out, {}, {d}), picture({{a, green}}));
}

TEST(DynamicMesh, RefusedUpdatesChangeNothing) {
  Output out;
  SoftBackend backend(desc_of(Visibility::full, out));
  Quads quads(2);
  quads.place(0, a);
  quads.paint(0, linear_of(red));
  quads.place(1, b);
  quads.paint(1, linear_of(green));
  const MeshHandle mesh = *backend.create_mesh(quads.desc());
  MeshDesc rock_desc = quads.desc(false);
  rock_desc.label = "rock";
  const MeshHandle rock = *backend.create_mesh(rock_desc);
  const MaterialHandle material = *backend.create_material(unlit());
  const std::vector<std::uint32_t> before = render(backend, out, {}, {draw_of(mesh, material)});
  ASSERT_EQ(before, picture({{a, red}, {b, green}}));
  const std::vector<std::uint32_t> rock_before = render(backend, out, {}, {draw_of(rock, material)});
  ASSERT_EQ(rock_before, before);

  // One vertex more than the mesh holds, every array that long.
  Quads more(3);
  more.place(0, c);
  more.paint(0, linear_of(blue));
  more.place(1, c);
  const Status over = backend.update_mesh(mesh, more.update(9));
  EXPECT_EQ(over.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(over.message(), "mesh 'sparks': update of 9 vertices, over its capacity of 8");
  EXPECT_EQ(render(backend, out, {}, {draw_of(mesh, material)}), before);

  const Status fixed = backend.update_mesh(rock, more.update(4));
  EXPECT_EQ(fixed.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(fixed.message(), "mesh 'rock': update_mesh of a mesh that is not dynamic");
  EXPECT_EQ(render(backend, out, {}, {draw_of(rock, material)}), rock_before);
}

TEST(DynamicMesh, FixedPointUpdatesOutsideQ16RangeAreRefused) {
  if (!real_is_fixed) GTEST_SKIP() << "float coordinates have no such limit";
  Output out;
  SoftBackend backend(desc_of(Visibility::full, out));
  Quads quads(1);
  quads.place(0, a);
  quads.paint(0, linear_of(red));
  const DrawDesc d = draw_of(*backend.create_mesh(quads.desc()), *backend.create_material(unlit()));
  const std::vector<std::uint32_t> before = render(backend, out, {}, {d});
  quads.place(0, b);
  quads.paint(0, linear_of(blue));
  quads.positions[7] = 40000.0f;  // vertex 2's y
  const Status far = backend.update_mesh(d.mesh, quads.update(4));
  EXPECT_EQ(far.code(), ErrorCode::out_of_range);
  EXPECT_NE(far.message().find("mesh 'sparks': vertex 2 has coordinate"), std::string::npos) << far.message();
  EXPECT_EQ(render(backend, out, {}, {d}), before) << "nothing changed, colours included";
}

struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void throwing_check_handler(const char*, const char* message, const char*, int) {
  throw CheckFailure(message);
}

TEST(DynamicMesh, AnUpdateInsideAFrameIsACallersBug) {
  for (Visibility mode : {Visibility::full, Visibility::band, Visibility::scanline}) {
    Output out;
    SoftBackend backend(desc_of(mode, out));
    Quads quads(1);
    quads.place(0, a);
    const DrawDesc d = draw_of(*backend.create_mesh(quads.desc()), *backend.create_material(unlit()));
    ASSERT_TRUE(backend.begin_frame(target_of(backend, out), {}).ok());
    backend.draw(d);
    quads.place(0, b);
    const CheckHandler previous = set_check_handler(throwing_check_handler);
    EXPECT_THROW((void)backend.update_mesh(d.mesh, quads.update(4)), CheckFailure) << int(mode);
    set_check_handler(previous);
    ASSERT_TRUE(backend.end_frame().ok());
    EXPECT_EQ(out.pixels, picture({{a, white}})) << "the frame drew the mesh as it was, mode " << int(mode);
  }
}

// A lit, depth-tested scene of dynamic quads under a perspective camera: lit
// without normals, so per face (the face normals follow the positions); opaque
// and depth-tested, so scanline mode resolves it by polygon id; and an unlit
// additive quad over it.
struct LitScene {
  Quads quads{4};
  FrameDesc frame;

  LitScene() {
    frame.camera.view = glm::lookAt(glm::vec3(0.2f, 0.1f, 2.2f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(0.9f, 1.0f, 0.5f, 10.0f);
    frame.lights.count = 2;
    frame.lights.lights[0].direction = {0.4f, -0.5f, -1.0f};
    frame.lights.lights[0].color = {0.8f, 0.8f, 0.7f};
    frame.lights.lights[1].type = LightType::ambient;
    frame.lights.lights[1].color = {0.1f, 0.1f, 0.15f};
  }
  // Frame 0 keeps to the top of the image; frame 1 tilts the quads (other
  // normals) and moves them down, to rows outside frame 0's bounds.
  void pose(int f) {
    for (std::uint32_t q = 0; q < 4; ++q) {
      const float x = -0.9f + 0.45f * float(q), y = f == 0 ? 0.45f : -0.45f, tilt = f == 0 ? 0.0f : 0.2f * float(q + 1);
      const float v[12] = {x, y - 0.4f, -tilt, x + 0.5f, y - 0.4f, tilt, x + 0.5f, y + 0.4f, tilt, x, y + 0.4f, -tilt};
      std::copy(v, v + 12, quads.positions.begin() + 12 * q);
      quads.paint(q, {0.9f - 0.2f * float(q), 0.3f + 0.1f * float(f), 0.2f + 0.15f * float(q), 1.0f});
    }
  }
};

// The scene drawn from mesh `mesh` into a backend of the given mode.
std::vector<std::uint32_t> render_lit(SoftBackend& backend, Output& out, const LitScene& scene, MeshHandle mesh,
                                      MaterialHandle lit, MaterialHandle glow) {
  return render(backend, out, scene.frame, {draw_of(mesh, lit, 18), draw_of(mesh, glow, 6)});
}

struct LitMaterials {
  MaterialHandle lit, glow;
};
LitMaterials lit_materials(SoftBackend& backend) {
  MaterialDesc lit;
  lit.cull = CullMode::none;
  MaterialDesc glow = unlit();
  glow.blend = BlendMode::additive;
  glow.base_color = {0.3f, 0.3f, 0.3f, 0.5f};
  return {*backend.create_material(lit), *backend.create_material(glow)};
}

TEST(DynamicMesh, EveryVisibilityModeGivesTheBytesOfTheUpdatedContents) {
  LitScene scene;
  scene.pose(1);
  // References in full mode: the updated contents given at creation, to a
  // dynamic mesh and to a static one.
  std::vector<std::uint32_t> created, created_static;
  {
    Output out;
    SoftBackend backend(desc_of(Visibility::full, out));
    const LitMaterials m = lit_materials(backend);
    created = render_lit(backend, out, scene, *backend.create_mesh(scene.quads.desc()), m.lit, m.glow);
    created_static = render_lit(backend, out, scene, *backend.create_mesh(scene.quads.desc(false)), m.lit, m.glow);
  }
  // The float build's face normals are those of a static mesh, bit for bit;
  // the fixed build's come from the Q16.16 positions (soft_mesh.h).
  if (!real_is_fixed) {
    EXPECT_EQ(created, created_static);
  }
  const std::size_t lit_pixels =
      std::size_t(std::count_if(created.begin(), created.end(), [](std::uint32_t p) { return p != clear_pixel; }));
  EXPECT_GT(lit_pixels, std::size_t(size * size / 8)) << "the quads cover a good part of the image";

  for (Visibility mode : {Visibility::full, Visibility::band, Visibility::scanline}) {
    Output out;
    SoftBackend backend(desc_of(mode, out));
    const LitMaterials m = lit_materials(backend);
    scene.pose(0);
    const MeshHandle mesh = *backend.create_mesh(scene.quads.desc());
    const std::vector<std::uint32_t> first = render_lit(backend, out, scene, mesh, m.lit, m.glow);
    scene.pose(1);
    ASSERT_TRUE(backend.update_mesh(mesh, scene.quads.update(16)).ok());
    const std::vector<std::uint32_t> updated = render_lit(backend, out, scene, mesh, m.lit, m.glow);
    EXPECT_NE(updated, first) << "mode " << int(mode);
    EXPECT_EQ(updated, created) << "mode " << int(mode);
  }
}

// Positions only, after a first update that gave colours: the faces turn and
// move (normals and bounds follow), the colours stay.
TEST(DynamicMesh, APositionOnlyUpdateKeepsTheColoursOfTheLastOne) {
  LitScene scene;
  scene.pose(1);
  const std::vector<float> colours_1 = scene.quads.colors;
  std::vector<std::uint32_t> reference;
  {
    Output out;
    SoftBackend backend(desc_of(Visibility::full, out));
    const LitMaterials m = lit_materials(backend);
    reference = render_lit(backend, out, scene, *backend.create_mesh(scene.quads.desc()), m.lit, m.glow);
  }
  Output out;
  SoftBackend backend(desc_of(Visibility::band, out));
  const LitMaterials m = lit_materials(backend);
  scene.pose(0);
  const MeshHandle mesh = *backend.create_mesh(scene.quads.desc());
  scene.quads.colors = colours_1;
  MeshUpdateDesc colours = scene.quads.update(16);
  colours.positions = nullptr;
  ASSERT_TRUE(backend.update_mesh(mesh, colours).ok());
  scene.pose(1);
  MeshUpdateDesc positions = scene.quads.update(16);
  positions.colors = nullptr;
  ASSERT_TRUE(backend.update_mesh(mesh, positions).ok());
  EXPECT_EQ(render_lit(backend, out, scene, mesh, m.lit, m.glow), reference);
}

}  // namespace
}  // namespace facet
