// embed-rgb565: facet used as a device application uses it. The application owns
// its framebuffer, here a 320 x 240 RGB565 array such as an SPI panel takes; facet
// renders into it in place through a ColorSurface, with no copy and no Image. The
// scene is made directly with the backend contract: one mesh, one material, a
// camera and two lights, then 60 animated frames. The last frame goes to a PNG so
// the result can be seen; on a device it would go to the panel instead.
//
//   embed-rgb565 [OUT.png]     (default: embed-rgb565.png)
#include <cstdint>
#include <cstdio>
#include <vector>

#include "backends/display/png/png_io.h"
#include "backends/soft/soft_backend.h"
#include "runtime/assets/primitives.h"
#include "runtime/math/transform.h"

namespace {

constexpr int width = 320, height = 240;
constexpr int frame_count = 60;
constexpr float pi = 3.14159265358979323846f;

int report(const char* what, const facet::Status& status) {
  std::fprintf(stderr, "embed-rgb565: %s: %s\n", what, status.message().c_str());
  return 1;
}

facet::FrameDesc frame_desc() {
  facet::FrameDesc frame;
  frame.clear.color_value = {20, 40, 60, 0xFF};
  frame.camera.view = facet::math::look_at({0, 1.2f, 3.2f}, {0, 0, 0}, {0, 1, 0});
  frame.camera.projection = facet::math::perspective(pi / 3, float(width) / float(height), 0.1f, 10.0f);
  frame.lights.lights[0] = {facet::LightType::directional, {0.8f, 0.8f, 0.75f}, {-0.4f, -0.8f, -0.45f}};
  frame.lights.lights[1] = {facet::LightType::ambient, {0.2f, 0.2f, 0.25f}, {0, 0, -1}};
  frame.lights.count = 2;
  return frame;
}

}  // namespace

int main(int argc, char** argv) {
  const char* out_path = argc > 1 ? argv[1] : "embed-rgb565.png";

  // The application's framebuffer and facet's view of it.
  std::vector<std::uint16_t> framebuffer(width * height);
  facet::RenderTarget target;
  target.color = {framebuffer.data(), width * 2, width, height, facet::PixelFormat::rgb565};
  target.dither = true;  // 565 bands smooth gradients; ordered dither hides them

  facet::soft::SoftBackend backend;
  const facet::MeshData sphere = facet::icosphere(3);
  facet::Result<facet::MeshHandle> mesh = backend.create_mesh(sphere.desc("sphere"));
  if (!mesh) return report("create_mesh", mesh.status());
  facet::MaterialDesc material_desc;
  material_desc.base_color = {0.9f, 0.7f, 0.3f, 1};
  material_desc.label = "gold";
  facet::Result<facet::MaterialHandle> material = backend.create_material(material_desc);
  if (!material) return report("create_material", material.status());

  // The frame loop a device runs: nothing in it allocates.
  const facet::FrameDesc frame = frame_desc();
  for (int f = 0; f < frame_count; ++f) {
    if (facet::Status s = backend.begin_frame(target, frame); !s) return report("begin_frame", s);
    facet::DrawDesc draw;
    draw.mesh = *mesh;
    draw.material = *material;
    draw.model = facet::math::rotate(2 * pi * float(f) / frame_count, {0, 1, 0});
    backend.draw(draw);
    if (facet::Status s = backend.end_frame(); !s) return report("end_frame", s);
  }

  if (facet::Status s = facet::write_png(out_path, target.color); !s) return report("write_png", s);
  std::printf("embed-rgb565: %d frames, last one written to %s\n", frame_count, out_path);
  backend.destroy_material(*material);
  backend.destroy_mesh(*mesh);
  return 0;
}
