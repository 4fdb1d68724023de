// The backend contract's checks (runtime/backend/validate.h, Backend's entry
// points) are the same for every backend: a table of bad calls, one for each
// check, each made on the null, software and GLES2 backends, must come back with
// the same error code and message, or fire the same FACET_CHECK with the same
// message; and a good call succeeds on all three. The GLES2 backend joins where
// the machine has GL ES 2.0 (gles2_fixture.h; FACET_REQUIRE_GLES2=1 makes its
// absence a failure), else the table runs on the other two.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends/gles2/gles2_backend.h"
#include "backends/null/null_backend.h"
#include "backends/soft/soft_backend.h"
#include "runtime/backend/image.h"
#include "runtime/core/check.h"
#include "tests/gles2/gles2_fixture.h"

namespace facet::gles2::test {
namespace {

// What a call came back with: a Status's code and message, or the message of
// the FACET_CHECK it fired (code ok).
struct Outcome {
  bool checked = false;
  ErrorCode code = ErrorCode::ok;
  std::string message;
  friend bool operator==(const Outcome&, const Outcome&) = default;
};

std::ostream& operator<<(std::ostream& out, const Outcome& o) {
  if (o.checked) return out << "FACET_CHECK '" << o.message << "'";
  return out << error_code_name(o.code) << " '" << o.message << "'";
}

struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void throwing_check_handler(const char*, const char* message, const char*, int) {
  throw CheckFailure(message);
}

// ---- what the calls are made of ----------------------------------------------

const float triangle[9] = {-1, -1, 0, 3, -1, 0, -1, 3, 0};  // covers the whole target
const float quad[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
const std::uint16_t quad_indices[6] = {0, 1, 2, 0, 2, 3};
const std::uint16_t joints[12] = {};
const float weights[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
const float no_displacement[9] = {};
const std::uint8_t texels[16] = {255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255};

MeshDesc triangle_mesh(const char* label = "bad") {
  MeshDesc d;
  d.positions = triangle;
  d.vertex_count = 3;
  d.label = label;
  return d;
}

MeshDesc quad_mesh() {
  MeshDesc d;
  d.positions = quad;
  d.vertex_count = 4;
  d.indices16 = quad_indices;
  d.index_count = 6;
  d.label = "quad";
  return d;
}

TextureDesc texture_2x2() {
  TextureDesc d;
  d.pixels = texels;
  d.width = d.height = 2;
  d.label = "bad";
  return d;
}

// One backend's resources and target for a call, each made where a case needs it.
struct Bench {
  Backend& backend;
  Image image = std::move(Image::create(4, 4, PixelFormat::xrgb8888).value());

  RenderTarget target() {
    RenderTarget t;
    t.color = image.surface();
    return t;
  }
  Status begin() { return backend.begin_frame(target(), FrameDesc{}); }
  MeshHandle mesh(const MeshDesc& desc) { return backend.create_mesh(desc).value(); }
  MaterialHandle material(TextureHandle texture = {}) {
    MaterialDesc m;
    m.unlit = true;
    m.base_color_texture = texture;
    return backend.create_material(m).value();
  }
  TextureHandle texture() { return backend.create_texture(texture_2x2()).value(); }
  TextureHandle dynamic_texture() {
    TextureDesc d = texture_2x2();
    d.dynamic = true;
    return backend.create_texture(d).value();
  }
  // A draw of the whole mesh, or the range given, begun in a frame.
  Status draw(MeshHandle mesh, MaterialHandle material, std::uint32_t first = 0, std::uint32_t count = 0) {
    DrawDesc d;
    d.mesh = mesh;
    d.material = material;
    d.first_index = first;
    d.index_count = count;
    if (Status s = begin(); !s) return s;
    backend.draw(d);
    return backend.end_frame();
  }
};

struct Case {
  const char* name;
  std::function<Status(Bench&)> call;
  Outcome expected;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

Outcome refused(ErrorCode code, const char* message) { return {false, code, message}; }
Outcome checked(const char* message) { return {true, ErrorCode::ok, message}; }

// Every check of the contract, each once.
std::vector<Case> bad_calls() {
  using E = ErrorCode;
  std::vector<Case> cases;
  const auto add = [&](const char* name, std::function<Status(Bench&)> call, Outcome expected) {
    cases.push_back({name, std::move(call), std::move(expected)});
  };
  // create_mesh
  add(
      "MeshWithoutPositions",
      [](Bench& b) {
        MeshDesc d = triangle_mesh();
        d.positions = nullptr;
        return b.backend.create_mesh(d).status();
      },
      refused(E::invalid_argument, "mesh 'bad': no positions"));
  add(
      "MeshIndexPastItsVertices",
      [](Bench& b) {
        static const std::uint16_t indices[3] = {0, 1, 5};
        MeshDesc d = triangle_mesh();
        d.indices16 = indices;
        d.index_count = 3;
        return b.backend.create_mesh(d).status();
      },
      refused(E::out_of_range, "mesh 'bad': index 5 at position 2 is not below vertex_count 3"));
  add(
      "MeshOfUnknownTopology",
      [](Bench& b) {
        MeshDesc d = triangle_mesh();
        d.topology = PrimitiveTopology(9);
        return b.backend.create_mesh(d).status();
      },
      refused(E::unsupported, "mesh 'bad': unknown topology 9"));
  add(
      "MeshOfPartTriangles",
      [](Bench& b) {
        MeshDesc d = quad_mesh();
        d.index_count = 4;
        return b.backend.create_mesh(d).status();
      },
      refused(E::invalid_argument, "mesh 'quad': 4 indices is not a multiple of 3 (triangles)"));
  add(
      "DynamicMeshWithNormals",
      [](Bench& b) {
        MeshDesc d = triangle_mesh();
        d.normals = triangle;
        d.dynamic = true;
        return b.backend.create_mesh(d).status();
      },
      refused(E::invalid_argument, "mesh 'bad': a dynamic mesh has no normals"));
  add(
      "MeshWithJointsAndNoWeights",
      [](Bench& b) {
        MeshDesc d = triangle_mesh();
        d.joints = joints;
        d.joint_count = 1;
        return b.backend.create_mesh(d).status();
      },
      refused(E::invalid_argument, "mesh 'bad': joints and weights come together"));
  // create_texture
  add(
      "TextureWithoutPixels",
      [](Bench& b) {
        TextureDesc d = texture_2x2();
        d.pixels = nullptr;
        return b.backend.create_texture(d).status();
      },
      refused(E::invalid_argument, "texture 'bad': no pixels"));
  add(
      "TextureTooLarge",
      [](Bench& b) {
        TextureDesc d = texture_2x2();
        d.width = 9000;
        return b.backend.create_texture(d).status();
      },
      refused(E::out_of_range, "texture 'bad': larger than 8192 texels on a side"));
  add(
      "TextureOfUnknownFormat",
      [](Bench& b) {
        TextureDesc d = texture_2x2();
        d.format = TextureFormat(9);
        return b.backend.create_texture(d).status();
      },
      refused(E::unsupported, "texture 'bad': unknown format 9"));
  // create_material
  add(
      "MaterialWithNanCutoff",
      [](Bench& b) {
        MaterialDesc m;
        m.alpha_cutoff = std::nanf("");
        return b.backend.create_material(m).status();
      },
      refused(E::invalid_argument, "material: alpha_cutoff must be 0 or more (and not NaN)"));
  add(
      "MaterialOfUnknownBlend",
      [](Bench& b) {
        MaterialDesc m;
        m.blend = BlendMode(7);
        return b.backend.create_material(m).status();
      },
      refused(E::invalid_argument, "material: unknown blend mode"));
  add(
      "MaterialOfADestroyedTexture",
      [](Bench& b) {
        const TextureHandle t = b.texture();
        b.backend.destroy_texture(t);
        MaterialDesc m;
        m.base_color_texture = t;
        return b.backend.create_material(m).status();
      },
      refused(E::invalid_handle, "material: base_color_texture is not a live texture"));
  // update_mesh
  add(
      "UpdateOfAMeshNotDynamic",
      [](Bench& b) {
        MeshUpdateDesc u;
        u.vertex_count = 3;
        return b.backend.update_mesh(b.mesh(triangle_mesh("rock")), u);
      },
      refused(E::invalid_argument, "mesh 'rock': update_mesh of a mesh that is not dynamic"));
  add(
      "UpdateOverCapacity",
      [](Bench& b) {
        MeshDesc d = triangle_mesh("sparks");
        d.dynamic = true;
        MeshUpdateDesc u;
        u.vertex_count = 9;
        return b.backend.update_mesh(b.mesh(d), u);
      },
      refused(E::invalid_argument, "mesh 'sparks': update of 9 vertices, over its capacity of 3"));
  add(
      "UpdateInsideAFrame",
      [](Bench& b) {
        MeshDesc d = triangle_mesh("sparks");
        d.dynamic = true;
        const MeshHandle mesh = b.mesh(d);
        if (Status s = b.begin(); !s) return s;
        return b.backend.update_mesh(mesh, {});
      },
      checked("update_mesh: inside a frame (update between end_frame and begin_frame)"));
  add(
      "UpdateOfADestroyedMesh",
      [](Bench& b) {
        const MeshHandle mesh = b.mesh(triangle_mesh());
        b.backend.destroy_mesh(mesh);
        return b.backend.update_mesh(mesh, {});
      },
      checked("update_mesh: not a live mesh handle"));
  // create_texture, dynamic
  add(
      "DynamicTextureWithMipmaps",
      [](Bench& b) {
        TextureDesc d = texture_2x2();
        d.dynamic = true;
        d.mipmap_filter = MipmapFilter::nearest;
        return b.backend.create_texture(d).status();
      },
      refused(E::invalid_argument, "texture 'bad': a dynamic texture has no mipmaps (mipmap_filter must be none)"));
  // update_texture
  add(
      "UpdateOfATextureThatIsNotDynamic",
      [](Bench& b) {
        TextureUpdateDesc u{texels, 0, 0, 1, 1};
        return b.backend.update_texture(b.texture(), u);
      },
      refused(E::invalid_argument, "texture 'bad': update_texture of a texture that is not dynamic"));
  add(
      "TextureUpdateWithoutPixels",
      [](Bench& b) {
        return b.backend.update_texture(b.dynamic_texture(), TextureUpdateDesc{nullptr, 0, 0, 1, 1});
      },
      refused(E::invalid_argument, "texture 'bad': update_texture with no pixels"));
  add(
      "TextureUpdateOfZeroSize",
      [](Bench& b) {
        return b.backend.update_texture(b.dynamic_texture(), TextureUpdateDesc{texels, 0, 0, 0, 1});
      },
      refused(E::invalid_argument, "texture 'bad': update_texture of zero size"));
  add(
      "TextureUpdateOutsideTheTexture",
      [](Bench& b) {
        return b.backend.update_texture(b.dynamic_texture(), TextureUpdateDesc{texels, 1, 0, 2, 1});
      },
      refused(E::out_of_range, "texture 'bad': update_texture of 2x1 texels at (1, 0) is outside its 2x2"));
  add(
      "TextureUpdateInsideAFrame",
      [](Bench& b) {
        const TextureHandle texture = b.dynamic_texture();
        if (Status s = b.begin(); !s) return s;
        return b.backend.update_texture(texture, TextureUpdateDesc{texels, 0, 0, 1, 1});
      },
      checked("update_texture: inside a frame (update between end_frame and begin_frame)"));
  add(
      "UpdateOfADestroyedTexture",
      [](Bench& b) {
        const TextureHandle texture = b.dynamic_texture();
        b.backend.destroy_texture(texture);
        return b.backend.update_texture(texture, TextureUpdateDesc{texels, 0, 0, 1, 1});
      },
      checked("update_texture: not a live texture handle"));
  // destroy_*
  add(
      "MeshDestroyedTwice",
      [](Bench& b) {
        const MeshHandle mesh = b.mesh(triangle_mesh());
        b.backend.destroy_mesh(mesh);
        b.backend.destroy_mesh(mesh);
        return Status{};
      },
      checked("destroy_mesh: not a live mesh handle"));
  add(
      "TextureDestroyedTwice",
      [](Bench& b) {
        const TextureHandle texture = b.texture();
        b.backend.destroy_texture(texture);
        b.backend.destroy_texture(texture);
        return Status{};
      },
      checked("destroy_texture: not a live texture handle"));
  add(
      "MaterialDestroyedTwice",
      [](Bench& b) {
        const MaterialHandle material = b.material();
        b.backend.destroy_material(material);
        b.backend.destroy_material(material);
        return Status{};
      },
      checked("destroy_material: not a live material handle"));
  // begin_frame, end_frame
  add(
      "TargetWithoutPixels",
      [](Bench& b) {
        RenderTarget t = b.target();
        t.color.pixels = nullptr;
        return b.backend.begin_frame(t, {});
      },
      refused(E::invalid_argument, "render target: colour surface has no pixels"));
  add(
      "TargetWithAShortStride",
      [](Bench& b) {
        RenderTarget t = b.target();
        t.color.stride_bytes = 4;
        return b.backend.begin_frame(t, {});
      },
      refused(E::invalid_argument, "render target: stride 4 is shorter than a row"));
  add(
      "ViewportTooLarge",
      [](Bench& b) {
        RenderTarget t = b.target();
        t.viewport = {0, 0, 9000, 4};
        return b.backend.begin_frame(t, {});
      },
      refused(E::out_of_range, "render target: viewport larger than 8192 pixels"));
  add(
      "FrameOfUnknownAntiAliasing",
      [](Bench& b) {
        FrameDesc f;
        f.anti_aliasing = AntiAliasing(9);
        return b.backend.begin_frame(b.target(), f);
      },
      refused(E::invalid_argument, "frame: unknown anti_aliasing"));
  add(
      "FrameBegunTwice",
      [](Bench& b) {
        if (Status s = b.begin(); !s) return s;
        return b.begin();
      },
      checked("begin_frame: the previous frame was not ended"));
  add(
      "FrameEndedUnbegun", [](Bench& b) { return b.backend.end_frame(); }, checked("end_frame: no frame begun"));
  // draw
  add(
      "DrawOutsideAFrame",
      [](Bench& b) {
        DrawDesc d;
        d.mesh = b.mesh(triangle_mesh());
        d.material = b.material();
        b.backend.draw(d);
        return Status{};
      },
      checked("draw: outside begin_frame/end_frame"));
  add(
      "DrawOfADestroyedMesh",
      [](Bench& b) {
        const MeshHandle mesh = b.mesh(triangle_mesh());
        b.backend.destroy_mesh(mesh);
        return b.draw(mesh, b.material());
      },
      checked("draw: not a live mesh handle"));
  add(
      "DrawOfADestroyedMaterial",
      [](Bench& b) {
        const MaterialHandle material = b.material();
        b.backend.destroy_material(material);
        return b.draw(b.mesh(triangle_mesh()), material);
      },
      checked("draw: not a live material handle"));
  add(
      "DrawPastItsMesh", [](Bench& b) { return b.draw(b.mesh(quad_mesh()), b.material(), 3, 6); },
      checked("draw: index range outside the mesh"));
  add(
      "DrawOfPartPrimitives", [](Bench& b) { return b.draw(b.mesh(quad_mesh()), b.material(), 0, 4); },
      checked("draw: index range is not whole primitives"));
  add(
      "DrawStartingMidPrimitive", [](Bench& b) { return b.draw(b.mesh(quad_mesh()), b.material(), 1, 3); },
      checked("draw: index range is not whole primitives"));
  add(
      "DrawWithADestroyedTexture",
      [](Bench& b) {
        const TextureHandle texture = b.texture();
        const MaterialHandle material = b.material(texture);
        b.backend.destroy_texture(texture);
        return b.draw(b.mesh(triangle_mesh()), material);
      },
      checked("draw: the material's texture was destroyed"));
  add(
      "SkinnedDrawWithoutJointMatrices",
      [](Bench& b) {
        MeshDesc d = triangle_mesh();
        d.joints = joints;
        d.weights = weights;
        d.joint_count = 1;
        return b.draw(b.mesh(d), b.material());
      },
      checked("draw: a skinned mesh needs joint matrices"));
  const auto morphed_draw = [](Bench& b, std::uint32_t weight_count, const float* draw_weights) {
    static const MorphTargetDesc target{no_displacement, nullptr};
    MeshDesc d = triangle_mesh();
    d.morph_targets = &target;
    d.morph_target_count = 1;
    DrawDesc draw;
    draw.mesh = b.mesh(d);
    draw.material = b.material();
    draw.morph_weights = draw_weights;
    draw.morph_weight_count = weight_count;
    if (Status s = b.begin(); !s) return s;
    b.backend.draw(draw);
    return b.backend.end_frame();
  };
  add(
      "DrawWithMoreWeightsThanTargets",
      [=](Bench& b) {
        static const float two[2] = {0.5f, 0.5f};
        return morphed_draw(b, 2, two);
      },
      checked("draw: more morph weights than the mesh has targets"));
  add(
      "DrawWithAWeightCountAndNoWeights", [=](Bench& b) { return morphed_draw(b, 1, nullptr); },
      checked("draw: morph_weight_count without weights"));
  return cases;
}

// ---- the backends --------------------------------------------------------------

struct Maker {
  const char* name;
  std::function<std::unique_ptr<Backend>()> make;
};

// GL ES 2.0 where the machine has it: probed once, and said why not once.
bool gles2_available() {
  static const bool available = [] {
    Result<std::unique_ptr<Gles2Backend>> probe = Gles2Backend::create();
    if (probe) return true;
    if (probe.code() != ErrorCode::device_unavailable || env_is_one("FACET_REQUIRE_GLES2")) {
      ADD_FAILURE() << "Gles2Backend::create: " << error_code_name(probe.code()) << ": " << probe.error().message;
      return false;
    }
    std::printf("no GL ES 2.0 here, the GLES2 backend is left out: %s\n", probe.error().message.c_str());
    return false;
  }();
  return available;
}

std::vector<Maker> backends() {
  std::vector<Maker> makers = {
      {"null", [] { return std::unique_ptr<Backend>(std::make_unique<null::NullBackend>()); }},
      {"soft", [] { return std::unique_ptr<Backend>(std::make_unique<soft::SoftBackend>()); }},
  };
  if (gles2_available())
    makers.push_back({"gles2", [] { return std::unique_ptr<Backend>(std::move(Gles2Backend::create().value())); }});
  return makers;
}

// The call on a fresh backend: a FACET_CHECK leaves a backend mid-call.
Outcome outcome_of(const Maker& maker, const Case& c) {
  std::unique_ptr<Backend> backend = maker.make();
  Bench bench{*backend};
  const CheckHandler previous = set_check_handler(throwing_check_handler);
  Outcome out;
  try {
    const Status s = c.call(bench);
    out = {false, s.code(), s.message()};
  } catch (const CheckFailure& failure) {
    out = checked(failure.what());
  }
  set_check_handler(previous);
  return out;
}

class BadCall : public ::testing::TestWithParam<Case> {};

TEST_P(BadCall, EveryBackendRefusesItAlike) {
  const Case& c = GetParam();
  for (const Maker& maker : backends()) EXPECT_EQ(outcome_of(maker, c), c.expected) << maker.name;
}

INSTANTIATE_TEST_SUITE_P(BackendContract, BadCall, ::testing::ValuesIn(bad_calls()),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(BackendContract, TheTableHasEveryCheckOnce) {
  std::vector<std::string> seen;
  for (const Case& c : bad_calls()) {
    for (const std::string& s : seen) EXPECT_NE(s, c.name);
    seen.push_back(c.name);
  }
  EXPECT_GE(seen.size(), 33u);
}

// The good call: a textured triangle drawn whole, on every backend, the same
// counts and the same picture (a white texture, unlit: white).
TEST(BackendContract, AGoodCallSucceedsOnEveryBackend) {
  for (const Maker& maker : backends()) {
    std::unique_ptr<Backend> backend = maker.make();
    Bench b{*backend};
    Result<TextureHandle> texture = backend->create_texture(texture_2x2());
    ASSERT_TRUE(texture.ok()) << maker.name << ": " << texture.error().message;
    Result<MeshHandle> mesh = backend->create_mesh(triangle_mesh("good"));
    ASSERT_TRUE(mesh.ok()) << maker.name << ": " << mesh.error().message;
    const Status drawn = b.draw(*mesh, b.material(*texture));
    EXPECT_TRUE(drawn.ok()) << maker.name << ": " << drawn.message();
    EXPECT_EQ(backend->stats().draws, 1u) << maker.name;
    EXPECT_EQ(backend->stats().triangles_submitted, 1u) << maker.name;
    if (std::string(maker.name) != "null") {
      EXPECT_EQ(b.image.pixel(1, 1), (Rgba8{255, 255, 255, 255})) << maker.name;
    }
  }
}

// A dynamic texture updated in place: the same handle samples the new texels,
// a whole update and then one of a single texel (the one an untextured-coordinate
// mesh samples: texcoord (0, 0)), on every backend.
TEST(BackendContract, AnUpdatedTextureSamplesTheNewTexelsOnEveryBackend) {
  const std::uint8_t red[16] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
  const std::uint8_t green[4] = {0, 255, 0, 255};
  for (const Maker& maker : backends()) {
    std::unique_ptr<Backend> backend = maker.make();
    Bench b{*backend};
    const TextureHandle texture = b.dynamic_texture();
    const MaterialHandle material = b.material(texture);
    const MeshHandle mesh = b.mesh(triangle_mesh("good"));
    ASSERT_TRUE(b.draw(mesh, material).ok()) << maker.name;
    ASSERT_TRUE(backend->update_texture(texture, TextureUpdateDesc{red, 0, 0, 2, 2}).ok()) << maker.name;
    ASSERT_TRUE(b.draw(mesh, material).ok()) << maker.name;
    if (std::string(maker.name) != "null") {
      EXPECT_EQ(b.image.pixel(1, 1), (Rgba8{255, 0, 0, 255})) << maker.name;
    }
    ASSERT_TRUE(backend->update_texture(texture, TextureUpdateDesc{green, 0, 0, 1, 1}).ok()) << maker.name;
    ASSERT_TRUE(b.draw(mesh, material).ok()) << maker.name;
    if (std::string(maker.name) != "null") {
      EXPECT_EQ(b.image.pixel(1, 1), (Rgba8{0, 255, 0, 255})) << maker.name;
    }
  }
}

}  // namespace
}  // namespace facet::gles2::test
