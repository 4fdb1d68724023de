// facet-microbench: fill rate (Mpixel/s) and triangle rate (Mtri/s) of the
// software backend, through the backend contract as an application drives it.
// Cases: flat and Gouraud lit triangles, small (about 10 pixels each, a grid of
// them over the whole target) and large (two triangles making a quad over 81 %
// of it), into 320 x 240 RGB565 and 800 x 480 XRGB8888. One iteration is one
// frame: begin_frame, one draw, end_frame, with no clears and no depth test, so
// the time is triangle setup and span filling.
#include <benchmark/benchmark.h>

#include <array>
#include <string>

#include "backends/soft/soft_backend.h"
#include "runtime/assets/primitives.h"
#include "runtime/backend/image.h"
#include "runtime/core/random.h"

namespace {

using facet::MeshData;

struct TargetCase {
  const char* name;
  int width, height;
  facet::PixelFormat format;
};

enum class TriangleSize { small, large };

constexpr std::array<TargetCase, 2> targets = {{
    {"320x240_RGB565", 320, 240, facet::PixelFormat::rgb565},
    {"800x480_XRGB8888", 800, 480, facet::PixelFormat::xrgb8888},
}};

// Appends a triangle in NDC, counter-clockwise, facing the camera, each vertex
// its own colour so that Gouraud interpolation has work to do.
void add_triangle(MeshData& mesh, const float (&xy)[3][2], facet::Random& random) {
  for (const auto& p : xy) {
    mesh.positions.insert(mesh.positions.end(), {p[0], p[1], 0.0f});
    mesh.normals.insert(mesh.normals.end(), {0.0f, 0.0f, 1.0f});
    mesh.colors.insert(mesh.colors.end(), {random.next_float01(), random.next_float01(), random.next_float01(), 1});
  }
}

// One right triangle with 4.5-pixel legs (about 10 pixels) in every 8 x 8 cell.
MeshData small_triangles(int width, int height) {
  facet::Random random(1);
  MeshData mesh;
  const float px = 2.0f / static_cast<float>(width), py = 2.0f / static_cast<float>(height);
  for (int y = 0; y + 8 <= height; y += 8) {
    for (int x = 0; x + 8 <= width; x += 8) {
      const float x0 = -1 + (static_cast<float>(x) + 1.25f) * px, y0 = -1 + (static_cast<float>(y) + 1.25f) * py;
      add_triangle(mesh, {{x0, y0}, {x0 + 4.5f * px, y0}, {x0, y0 + 4.5f * py}}, random);
    }
  }
  return mesh;
}

// A quad over the middle 90 % of each axis, as two triangles.
MeshData large_triangles() {
  facet::Random random(2);
  MeshData mesh;
  add_triangle(mesh, {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f}}, random);
  add_triangle(mesh, {{-0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.9f}}, random);
  return mesh;
}

void raster_rate(benchmark::State& state, TargetCase target_case, facet::Shading shading, TriangleSize size) {
  facet::Result<facet::Image> image = facet::Image::create(target_case.width, target_case.height, target_case.format);
  if (!image) return state.SkipWithError(image.error().message.c_str());
  facet::soft::SoftBackend backend;
  const MeshData mesh =
      size == TriangleSize::small ? small_triangles(target_case.width, target_case.height) : large_triangles();
  facet::Result<facet::MeshHandle> handle = backend.create_mesh(mesh.desc("bench"));
  if (!handle) return state.SkipWithError(handle.error().message.c_str());
  facet::MaterialDesc material_desc;
  material_desc.shading = shading;
  material_desc.depth_test = false;
  material_desc.depth_write = false;
  facet::Result<facet::MaterialHandle> material = backend.create_material(material_desc);
  if (!material) return state.SkipWithError(material.error().message.c_str());

  facet::RenderTarget target;
  target.color = image->surface();
  facet::FrameDesc frame;
  frame.clear.color = false;
  frame.clear.depth = false;
  frame.lights.lights[0] = {facet::LightType::directional, {0.8f, 0.8f, 0.8f}, {0.3f, -0.4f, -1}};
  frame.lights.lights[1] = {facet::LightType::ambient, {0.2f, 0.2f, 0.2f}, {0, 0, -1}};
  frame.lights.count = 2;
  facet::DrawDesc draw;
  draw.mesh = *handle;
  draw.material = *material;

  double pixels = 0, triangles = 0;
  for (auto _ : state) {
    if (facet::Status s = backend.begin_frame(target, frame); !s) return state.SkipWithError(s.message().c_str());
    backend.draw(draw);
    if (facet::Status s = backend.end_frame(); !s) return state.SkipWithError(s.message().c_str());
    const facet::BackendStats stats = backend.stats();
    pixels += static_cast<double>(stats.pixels_written);
    triangles += static_cast<double>(stats.triangles_rasterized);
  }
  benchmark::DoNotOptimize(image->pixels.data());
  state.counters["Mpixel"] = benchmark::Counter(pixels / 1e6, benchmark::Counter::kIsRate);
  state.counters["Mtri"] = benchmark::Counter(triangles / 1e6, benchmark::Counter::kIsRate);
  state.counters["px/tri"] = benchmark::Counter(triangles > 0 ? pixels / triangles : 0);
}

void register_cases() {
  struct ShadingCase {
    const char* name;
    facet::Shading shading;
  };
  constexpr ShadingCase shadings[] = {{"flat", facet::Shading::flat}, {"gouraud", facet::Shading::gouraud}};
  constexpr std::pair<const char*, TriangleSize> sizes[] = {{"small", TriangleSize::small},
                                                            {"large", TriangleSize::large}};
  for (const TargetCase& target : targets)
    for (const ShadingCase& shading : shadings)
      for (const auto& [size_name, size] : sizes) {
        const std::string name = std::string(shading.name) + "/" + size_name + "/" + target.name;
        benchmark::RegisterBenchmark(name.c_str(), raster_rate, target, shading.shading, size);
      }
}

}  // namespace

int main(int argc, char** argv) {
  register_cases();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
