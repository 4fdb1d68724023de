// camera-room: a camera's live picture on a screen in a room, drawn by the
// software backend. The room is the inside of a lit cube; the screen is a quad
// on its back wall whose unlit material samples the camera texture
// (backends/camera/camera_texture.h), updated before every frame. Without a
// camera, or when it goes away, the screen shows the placeholder and the room
// goes on rendering. The last frame goes to a PNG. The camera is the device
// configuration's camera section (docs/CONFIG.md: FACET_CONFIG, FACET_CAMERA,
// FACET_CAMERA_DEVICE, ...), its device replaced by DEVICE where given.
//
//   camera-room [DEVICE [OUT.png [FRAMES]]]   (DEVICE: /dev/videoN, or a driver name such as vivid;
//                                              default OUT camera-room.png, FRAMES 30)
#include <poll.h>
#include <time.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "backends/camera/camera_texture.h"
#include "backends/display/png/png_io.h"
#include "backends/soft/soft_backend.h"
#include "runtime/assets/primitives.h"
#include "runtime/config/config_sources.h"
#include "runtime/math/transform.h"

namespace {

constexpr int width = 320, height = 240;
constexpr float pi = 3.14159265358979323846f;

int report(const char* what, const facet::Status& status) {
  std::fprintf(stderr, "camera-room: %s: %s\n", what, status.message().c_str());
  return 1;
}

std::int64_t now_ns() {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return std::int64_t(t.tv_sec) * 1000000000 + t.tv_nsec;
}

facet::FrameDesc frame_desc() {
  facet::FrameDesc frame;
  frame.clear.color_value = {0, 0, 0, 0xFF};
  frame.camera.view = facet::math::look_at({0.6f, 0.2f, 1.6f}, {0, 0, -1}, {0, 1, 0});
  frame.camera.projection = facet::math::perspective(pi / 2.5f, float(width) / float(height), 0.05f, 10.0f);
  frame.lights.lights[0].type = facet::LightType::point;
  frame.lights.lights[0].color = {2.0f, 1.9f, 1.8f};
  frame.lights.lights[0].position = {0, 1.2f, 0.5f};
  frame.lights.lights[1].type = facet::LightType::ambient;
  frame.lights.lights[1].color = {0.15f, 0.15f, 0.18f};
  frame.lights.count = 2;
  return frame;
}

// A 16:9 quad just in front of the back wall (z = -2), texcoord (0, 0) at its top left.
facet::MeshDesc screen_quad() {
  static const float positions[12] = {-1.2f, -0.5f, -1.98f, 1.2f,  -0.5f, -1.98f,
                                      1.2f,  0.85f, -1.98f, -1.2f, 0.85f, -1.98f};
  static const float texcoords[8] = {0, 1, 1, 1, 1, 0, 0, 0};
  static const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  facet::MeshDesc d;
  d.positions = positions;
  d.texcoords = texcoords;
  d.vertex_count = 4;
  d.indices16 = indices;
  d.index_count = 6;
  d.label = "screen";
  return d;
}

// The camera section as the capture takes it (the format is four characters: the configuration checks it).
facet::camera::V4l2CameraDesc camera_of(const facet::config::CameraConfig& c) {
  facet::camera::V4l2CameraDesc d;
  d.device = c.device;
  d.fourcc = 0;
  for (std::size_t i = 0; i < 4 && i < c.format.size(); ++i)
    d.fourcc |= std::uint32_t(std::uint8_t(c.format[i])) << (8 * i);
  d.width = std::uint32_t(c.width);
  d.height = std::uint32_t(c.height);
  d.fps = std::uint32_t(c.fps);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  facet::config::CommandLineConfig command_line;
  if (argc > 1) command_line.assignments.push_back(std::string("camera.device=") + argv[1]);
  auto config = facet::config::resolve_config(facet::config::process_environment(), command_line);
  if (!config) return report("configuration", config.status());
  const char* out_path = argc > 2 ? argv[2] : "camera-room.png";
  const int frames = argc > 3 ? std::atoi(argv[3]) : 30;
  std::vector<std::uint32_t> pixels(width * height);
  facet::RenderTarget target;
  target.color = {pixels.data(), width * 4, width, height, facet::PixelFormat::xrgb8888};

  facet::soft::SoftBackend backend;
  facet::camera::CameraTextureDesc camera_desc;
  camera_desc.camera = camera_of(config->config.camera);
  auto camera = facet::camera::CameraTexture::create(backend, camera_desc, now_ns());
  if (!camera) return report("camera texture", camera.status());

  const facet::MeshData room = facet::cube(2.0f);
  auto room_mesh = backend.create_mesh(room.desc("room"));
  auto screen_mesh = backend.create_mesh(screen_quad());
  facet::MaterialDesc walls;
  walls.base_color = {0.7f, 0.65f, 0.55f, 1};
  walls.cull = facet::CullMode::front;  // seen from inside
  walls.two_sided_lighting = true;      // lit on the inside
  walls.shading = facet::Shading::phong;
  walls.label = "walls";
  facet::MaterialDesc screen;
  screen.unlit = true;
  screen.base_color_texture = (*camera)->texture();
  screen.label = "screen";
  auto walls_material = backend.create_material(walls);
  auto screen_material = backend.create_material(screen);
  if (!room_mesh || !screen_mesh || !walls_material || !screen_material)
    return report("scene", facet::make_error(facet::ErrorCode::out_of_memory, "the room's resources"));

  const facet::FrameDesc frame = frame_desc();
  for (int f = 0; f < frames; ++f) {
    pollfd ready{(*camera)->camera() ? (*camera)->camera()->fd() : -1, POLLIN, 0};
    ::poll(&ready, 1, 40);  // a frame loop waits here for the camera's fd, among others
    if (facet::Status s = (*camera)->update(now_ns()); !s) return report("camera update", s);
    if (facet::Status s = backend.begin_frame(target, frame); !s) return report("begin_frame", s);
    facet::DrawDesc draw;
    draw.mesh = *room_mesh;
    draw.material = *walls_material;
    backend.draw(draw);
    draw.mesh = *screen_mesh;
    draw.material = *screen_material;
    backend.draw(draw);
    if (facet::Status s = backend.end_frame(); !s) return report("end_frame", s);
  }
  if (facet::Status s = facet::write_png(out_path, target.color); !s) return report("write_png", s);
  std::printf("camera-room: %d frames, %llu camera frames shown (%s), last one written to %s\n", frames,
              static_cast<unsigned long long>((*camera)->frames_shown()),
              (*camera)->state() == facet::camera::CameraState::live ? "live" : "placeholder", out_path);
  backend.destroy_material(*screen_material);
  backend.destroy_material(*walls_material);
  backend.destroy_mesh(*screen_mesh);
  backend.destroy_mesh(*room_mesh);
  return 0;
}
