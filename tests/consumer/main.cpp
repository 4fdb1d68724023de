// A program outside facet's tree that uses only the installed package: it renders
// one unlit white triangle with facet::soft into a 16x16 XRGB8888 surface and checks
// that the pixel at the centre became white while a corner kept the clear colour.
// tests/install builds it once with find_package(facet) and once with pkg-config.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "backends/soft/soft_backend.h"
#include "runtime/backend/pixel_format.h"
#include "runtime/math/real.h"

// The build that installed the package says which number type it used; reaching
// here with the other one means the package lost FACET_FIXED_POINT on the way.
#ifdef FACET_EXPECT_FIXED_POINT
static_assert(facet::real_is_fixed == (FACET_EXPECT_FIXED_POINT != 0),
              "the installed package did not pass on FACET_FIXED_POINT");
#endif

namespace {

constexpr int surface_size = 16;

int fail(const char* what, const std::string& why) {
  std::fprintf(stderr, "consumer: %s: %s\n", what, why.c_str());
  return 1;
}

bool is_white(facet::Rgba8 c) {
  // Unlit white times the default white vertex colour; allow a rounding step or so.
  return c.r >= 0xF0 && c.g >= 0xF0 && c.b >= 0xF0;
}

}  // namespace

int main() {
  facet::soft::SoftBackend backend;

  // Counter-clockwise in NDC, so front-facing under the identity camera; it covers
  // the centre of the surface and none of its corners.
  const float positions[] = {-0.9f, -0.9f, 0.0f, 0.9f, -0.9f, 0.0f, 0.0f, 0.9f, 0.0f};
  facet::MeshDesc mesh_desc;
  mesh_desc.positions = positions;
  mesh_desc.vertex_count = 3;
  mesh_desc.label = "consumer triangle";
  auto mesh = backend.create_mesh(mesh_desc);
  if (!mesh) return fail("create_mesh", mesh.error().message);

  facet::MaterialDesc material_desc;
  material_desc.unlit = true;
  material_desc.label = "consumer white";
  auto material = backend.create_material(material_desc);
  if (!material) return fail("create_material", material.error().message);

  std::uint32_t pixels[surface_size * surface_size];
  std::memset(pixels, 0x5A, sizeof pixels);  // neither the clear colour nor white
  facet::RenderTarget target;
  target.color.pixels = pixels;
  target.color.width = surface_size;
  target.color.height = surface_size;
  target.color.format = facet::PixelFormat::xrgb8888;

  facet::FrameDesc frame;  // clears to opaque black, identity camera
  if (auto status = backend.begin_frame(target, frame); !status) return fail("begin_frame", status.message());
  facet::DrawDesc draw;
  draw.mesh = *mesh;
  draw.material = *material;
  backend.draw(draw);
  if (auto status = backend.end_frame(); !status) return fail("end_frame", status.message());

  const auto pixel = [&](int x, int y) {
    return facet::decode_pixel(target.color.format, &pixels[y * surface_size + x]);
  };
  const facet::Rgba8 centre = pixel(surface_size / 2, surface_size / 2);
  const facet::Rgba8 corner = pixel(0, 0);
  std::printf("consumer: backend %s, real is %s, centre %02x%02x%02x, corner %02x%02x%02x\n", backend.name(),
              facet::real_is_fixed ? "fixed" : "float", centre.r, centre.g, centre.b, corner.r, corner.g, corner.b);
  if (!is_white(centre)) return fail("render", "the triangle did not reach the centre pixel");
  if (!(corner == frame.clear.color_value)) return fail("render", "the corner does not hold the clear colour");
  return 0;
}
