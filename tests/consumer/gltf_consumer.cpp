// The installed facet::gltf used from outside facet's tree: a one-triangle glTF
// held in memory (its buffer a data URI, so no file is read) is loaded, uploaded
// through the render front end and drawn with facet::soft; the centre pixel must
// turn white and a corner keep the clear colour.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "backends/soft/soft_backend.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/pixel_format.h"
#include "runtime/render/front_end.h"

namespace {

// Positions (-0.9, -0.9, 0), (0.9, -0.9, 0), (0, 0.9, 0) as little-endian floats,
// base64: counter-clockwise, covering the centre and no corner under the identity
// camera; the material is unlit white.
const char gltf[] = R"({
  "asset": {"version": "2.0"},
  "extensionsUsed": ["KHR_materials_unlit"],
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,ZmZmv2ZmZr8AAAAAZmZmP2ZmZr8AAAAAAAAAAGZmZj8AAAAA"}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [-0.9, -0.9, 0], "max": [0.9, 0.9, 0]}],
  "materials": [{"extensions": {"KHR_materials_unlit": {}}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
  "nodes": [{"mesh": 0}],
  "scenes": [{"nodes": [0]}]
})";

int fail(const char* what, const std::string& why) {
  std::fprintf(stderr, "gltf consumer: %s: %s\n", what, why.c_str());
  return 1;
}

}  // namespace

int main() {
  auto loaded =
      facet::load_gltf_from_memory(reinterpret_cast<const std::uint8_t*>(gltf), sizeof gltf - 1, "consumer.gltf", "");
  if (!loaded) return fail("load", loaded.error().message);
  facet::soft::SoftBackend backend;
  facet::RenderFrontEnd front_end(backend);
  if (auto status = front_end.upload(loaded->scene, 0); !status) return fail("upload", status.message());

  constexpr int size = 16;
  std::uint32_t pixels[size * size];
  std::memset(pixels, 0x5A, sizeof pixels);
  facet::RenderTarget target;
  target.color.pixels = pixels;
  target.color.width = size;
  target.color.height = size;
  target.color.format = facet::PixelFormat::xrgb8888;
  facet::FrameDesc frame;  // clears to opaque black, identity camera
  if (auto status = front_end.render(target, frame); !status) return fail("render", status.message());

  const facet::Rgba8 centre = facet::decode_pixel(target.color.format, &pixels[(size / 2) * size + size / 2]);
  const facet::Rgba8 corner = facet::decode_pixel(target.color.format, &pixels[0]);
  std::printf("gltf consumer: %zu warnings, centre %02x%02x%02x, corner %02x%02x%02x\n", loaded->warnings.size(),
              centre.r, centre.g, centre.b, corner.r, corner.g, corner.b);
  if (centre.r < 0xF0 || centre.g < 0xF0 || centre.b < 0xF0) return fail("render", "the triangle missed the centre");
  if (corner.r != 0 || corner.g != 0 || corner.b != 0) return fail("render", "a corner is not the clear colour");
  return 0;
}
