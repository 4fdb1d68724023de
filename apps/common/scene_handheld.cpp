// "handheld": what a handheld's home screen might show, made for 320x240 RGB565
// and for benchmarks: a textured cube spinning and bobbing over a tiled floor,
// a small orb circling it, and a translucent status bar with three icons.
//
//   cube    24 vertices, Gouraud, specular, a 64x64 RGB565 "app icon" texture
//           (mipmapped, bilinear)
//   orb     uv sphere of 224 triangles, per-pixel (Phong) with a tight highlight
//   floor   a 12x12 grid (288 triangles), flat-shaded, a 32x32 RGB565 tile
//           texture repeated 6 times each way (mipmapped)
//   bar     unlit, alpha-blended over everything, no depth test; its three icons
//           sample the cube's texture
//
// Lights: a cool directional key light from the upper left, a warm point light
// over the front right of the orb's orbit (range 4), and ambient. The textures
// are flat colours that RGB565 stores exactly, so the only banding is the
// lighting's.
// Animation is a function of the frame: the cube turns once in 120 frames, the
// orb once in 240; frame 240 looks like frame 0.
#include <cstdint>
#include <glm/ext/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <utility>
#include <vector>

#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/math/transform.h"
#include "runtime/math/trig.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t cube_frames_per_turn = 120;
constexpr std::uint32_t orb_frames_per_turn = 240;
constexpr std::uint32_t floor_cells = 12;
constexpr float floor_half_extent = 3.0f;
constexpr float floor_y = -0.75f;
constexpr float fov_y = pi * 50 / 180;
constexpr float hud_distance = 1.0f;  // view-space distance of the status bar's plane

// 8-bit rgb to RGB565, for colours chosen so nothing is lost (r, b multiples of 8, g of 4).
constexpr std::uint16_t rgb565(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return static_cast<std::uint16_t>(((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3));
}

struct Texels {
  std::uint32_t size = 0;
  std::vector<std::uint16_t> pixels;  // RGB565, rows top to bottom
};

// A rounded app icon: dark frame, teal field with diagonal stripes, a white disc
// with a dark centre. Integer geometry only, so it is the same everywhere.
Texels icon_texels() {
  constexpr std::int32_t size = 64, frame = 4, disc = 14, hole = 5;
  Texels t{size, std::vector<std::uint16_t>(size * size)};
  for (std::int32_t y = 0; y < size; ++y) {
    for (std::int32_t x = 0; x < size; ++x) {
      const std::int32_t dx = 2 * x - (size - 1), dy = 2 * y - (size - 1);  // doubled, from the centre
      const std::int32_t r2 = dx * dx + dy * dy;
      std::uint16_t c = ((x + y) / 8) % 2 ? rgb565(56, 168, 176) : rgb565(32, 144, 152);
      if (r2 <= (2 * disc) * (2 * disc)) c = rgb565(248, 248, 240);
      if (r2 <= (2 * hole) * (2 * hole)) c = rgb565(16, 24, 48);
      if (x < frame || y < frame || x >= size - frame || y >= size - frame) c = rgb565(16, 24, 48);
      t.pixels[y * size + x] = c;
    }
  }
  return t;
}

Texels tile_texels() {
  constexpr std::int32_t size = 32, tile = 16;
  Texels t{size, std::vector<std::uint16_t>(size * size)};
  for (std::int32_t y = 0; y < size; ++y) {
    for (std::int32_t x = 0; x < size; ++x) {
      const bool grout = x % tile == 0 || y % tile == 0;
      const bool dark = (x / tile + y / tile) % 2 != 0;
      t.pixels[y * size + x] = grout ? rgb565(24, 28, 32) : dark ? rgb565(64, 72, 88) : rgb565(120, 128, 144);
    }
  }
  return t;
}

TextureDesc texture_desc(const Texels& t, const char* label) {
  TextureDesc desc;
  desc.pixels = t.pixels.data();
  desc.width = desc.height = t.size;
  desc.format = TextureFormat::rgb565;
  desc.mag_filter = TextureFilter::linear;
  desc.min_filter = TextureFilter::linear;
  desc.mipmap_filter = MipmapFilter::nearest;
  desc.label = label;
  return desc;
}

// floor_cells x floor_cells quads on y = floor_y facing up, uv repeating the tile
// texture every two cells.
MeshData floor_mesh() {
  MeshData mesh;
  constexpr std::uint32_t edge = floor_cells + 1;
  for (std::uint32_t j = 0; j < edge; ++j) {
    for (std::uint32_t i = 0; i < edge; ++i) {
      const float u = float(i) / float(floor_cells), v = float(j) / float(floor_cells);
      mesh.positions.insert(mesh.positions.end(),
                            {floor_half_extent * (2 * u - 1), floor_y, floor_half_extent * (2 * v - 1)});
      mesh.normals.insert(mesh.normals.end(), {0, 1, 0});
      mesh.texcoords.insert(mesh.texcoords.end(), {u * floor_cells / 2, v * floor_cells / 2});
    }
  }
  for (std::uint32_t j = 0; j < floor_cells; ++j) {
    for (std::uint32_t i = 0; i < floor_cells; ++i) {
      const auto at = [&](std::uint32_t di, std::uint32_t dj) {
        return static_cast<std::uint16_t>((j + dj) * edge + i + di);
      };
      // Counter-clockwise seen from above (+Y): z grows towards the viewer.
      mesh.indices16.insert(mesh.indices16.end(), {at(0, 0), at(0, 1), at(1, 1), at(0, 0), at(1, 1), at(1, 0)});
    }
  }
  return mesh;
}

// A unit quad in x, y in [0, 1] facing +Z, uv (0, 0) at the top left.
MeshData quad_mesh() {
  MeshData mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  mesh.texcoords = {0, 1, 1, 1, 1, 0, 0, 0};
  mesh.indices16 = {0, 1, 2, 0, 2, 3};
  return mesh;
}

class HandheldScene final : public DemoInstance {
 public:
  explicit HandheldScene(Backend& backend) : resources_(backend) {}

  Status create() {
    if (Status s = create_textures(); !s) return s;
    if (Status s = create_meshes(); !s) return s;
    return create_materials();
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    const FrameDesc desc = frame_desc(target);
    Backend& backend = resources_.backend();
    if (Status s = backend.begin_frame(target, desc); !s) return s;
    // Opaque nearest first, then the bar over everything.
    draw(mesh_.cube, material_.cube, cube_model(frame));
    draw(mesh_.orb, material_.orb, orb_model(frame));
    draw(mesh_.floor, material_.floor, glm::mat4(1.0f));
    draw_hud(desc.camera.view, target_aspect(target));
    return backend.end_frame();
  }

 private:
  struct Meshes {
    MeshHandle cube, orb, floor, quad;
  };
  struct Materials {
    MaterialHandle cube, orb, floor, bar, icon;
  };

  // The backend copies the texels: they need live only for the call.
  Status create_textures() {
    const Texels icon_pixels = icon_texels(), tile_pixels = tile_texels();
    Result<TextureHandle> icon = resources_.add_texture(texture_desc(icon_pixels, "handheld icon"));
    if (!icon) return icon.status();
    icon_ = *icon;
    Result<TextureHandle> tiles = resources_.add_texture(texture_desc(tile_pixels, "handheld floor tiles"));
    if (!tiles) return tiles.status();
    tiles_ = *tiles;
    return {};
  }

  Status create_meshes() {
    const std::pair<MeshHandle*, MeshData> meshes[] = {{&mesh_.cube, cube(0.5f)},
                                                       {&mesh_.orb, uv_sphere(8, 16, 0.18f)},
                                                       {&mesh_.floor, floor_mesh()},
                                                       {&mesh_.quad, quad_mesh()}};
    const char* labels[] = {"handheld cube", "handheld orb", "handheld floor", "handheld quad"};
    for (std::size_t i = 0; i < std::size(meshes); ++i) {
      Result<MeshHandle> handle = resources_.add_mesh(meshes[i].second, labels[i]);
      if (!handle) return handle.status();
      *meshes[i].first = *handle;
    }
    return {};
  }

  Status create_materials() {
    MaterialDesc cube;
    cube.base_color_texture = icon_;
    cube.specular = {0.35f, 0.35f, 0.35f};
    cube.shininess = 24;
    cube.label = "handheld cube";
    MaterialDesc orb;
    orb.base_color = {0.95f, 0.45f, 0.08f, 1};
    orb.shading = Shading::phong;
    orb.specular = {0.8f, 0.8f, 0.8f};
    orb.shininess = 64;
    orb.label = "handheld orb";
    MaterialDesc floor;
    floor.shading = Shading::flat;
    floor.base_color_texture = tiles_;
    floor.label = "handheld floor";
    MaterialDesc bar;
    bar.unlit = true;
    bar.base_color = {0.0f, 0.01f, 0.03f, 0.6f};
    bar.blend = BlendMode::alpha;
    bar.depth_test = bar.depth_write = false;
    bar.cull = CullMode::none;
    bar.label = "handheld status bar";
    MaterialDesc icon = bar;
    icon.base_color = {1, 1, 1, 1};
    icon.base_color_texture = icon_;
    icon.label = "handheld status icon";
    const std::pair<MaterialHandle*, MaterialDesc> materials[] = {{&material_.cube, cube},
                                                                  {&material_.orb, orb},
                                                                  {&material_.floor, floor},
                                                                  {&material_.bar, bar},
                                                                  {&material_.icon, icon}};
    for (const auto& [handle, desc] : materials) {
      Result<MaterialHandle> made = resources_.add_material(desc);
      if (!made) return made.status();
      *handle = *made;
    }
    return {};
  }

  FrameDesc frame_desc(const RenderTarget& target) const {
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {24, 28, 40, 0xFF};
    desc.camera.view = math::look_at({0, 1.1f, 3.2f}, {0, -0.1f, 0}, {0, 1, 0});
    desc.camera.projection = math::perspective(fov_y, target_aspect(target), 0.1f, 20.0f);
    add_light(desc.lights, LightType::directional, {0.75f, 0.78f, 0.85f},
              glm::normalize(glm::vec3(0.6f, -0.8f, -0.5f)));
    add_light(desc.lights, LightType::point, {1.6f, 1.1f, 0.6f});
    LightDesc& warm = desc.lights.lights[desc.lights.count - 1];
    warm.position = {0.9f, 0.6f, 0.9f};
    warm.range = 4.0f;
    add_light(desc.lights, LightType::ambient, {0.16f, 0.16f, 0.2f});
    return desc;
  }

  static glm::mat4 cube_model(std::uint32_t frame) {
    const float spin = turn_angle(frame, cube_frames_per_turn);
    const float bob = 0.08f * math::sin(spin);
    return glm::translate(glm::mat4(1.0f), {0, bob, 0}) * math::rotate(0.35f, {1, 0, 0}) *
           math::rotate(spin, {0, 1, 0});
  }

  static glm::mat4 orb_model(std::uint32_t frame) {
    const float angle = turn_angle(frame, orb_frames_per_turn);
    const glm::vec3 at = {1.05f * math::cos(angle), -0.2f, 1.05f * math::sin(angle)};
    return glm::translate(glm::mat4(1.0f), at);
  }

  void draw(MeshHandle mesh, MaterialHandle material, const glm::mat4& model) {
    DrawDesc d;
    d.mesh = mesh;
    d.material = material;
    d.model = model;
    resources_.backend().draw(d);
  }

  // The bar across the top eighth of the view and three icons on it, placed in
  // view space on the plane z = -hud_distance, so they keep their place on the
  // screen whatever the camera.
  void draw_hud(const glm::mat4& view, float aspect) {
    const glm::mat4 to_world = glm::inverse(view);
    const float half_height = hud_distance * math::tan(fov_y / 2), half_width = half_height * aspect;
    const float bar_height = half_height / 4;
    const auto place = [&](float x, float y, float width, float height) {
      return to_world * glm::translate(glm::mat4(1.0f), {x, y, -hud_distance}) *
             glm::scale(glm::mat4(1.0f), {width, height, 1});
    };
    draw(mesh_.quad, material_.bar, place(-half_width, half_height - bar_height, 2 * half_width, bar_height));
    const float icon = bar_height * 0.75f, gap = bar_height * 0.125f;
    for (int i = 0; i < 3; ++i)
      draw(mesh_.quad, material_.icon,
           place(half_width - (i + 1) * (icon + gap), half_height - bar_height + gap, icon, icon));
  }

  SceneResources resources_;
  TextureHandle icon_, tiles_;
  Meshes mesh_;
  Materials material_;
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_handheld_scene(Backend& backend) {
  return load_scene<HandheldScene>(backend);
}

}  // namespace facet::apps
