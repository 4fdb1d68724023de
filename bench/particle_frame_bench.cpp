// facet-particle-frame-bench: a frame of 10,000 additive particles through the
// render front end (RenderFrontEnd::upload_particles), on the software backend
// (this build's real: float or Q16.16) and on the GLES2 backend (Mesa llvmpipe
// on a headless EGL context, bench/mesa_reference/README.md), in one run.
//
// The system: one burst of --particles (default 10,000, the capacity) at time
// 0 into a box spread over the view (13 m x 7.6 m x 4 m, 6-10 m from the
// camera), drifting slowly in every direction under a little drag, a life of
// 1,000 s, so every particle lives for the whole run; soft-dot billboards of
// 0.05-0.07 m half width (about 2.5-4 pixels radius at 800x480, 60 degrees of
// vertical field of view), additive, dim warm colours so that overlaps add up.
//
// For each backend: --warmup frames (default 10), then --frames (default 60)
// timed, each frame 1/60 s of simulation (two 1/120 s steps) and, timed apart:
//   sim      SceneParticles::advance_to, the two steps
//   build    ParticleGeometry::build for the camera + Backend::update_mesh of a
//            dynamic mesh of its own (what render() does first for the system)
//   render   RenderFrontEnd::render: the build and update_mesh again, then
//            begin_frame, the draw and end_frame (gles2: with the read-back
//            of the framebuffer into the image, so GL has finished the frame)
// It prints each backend's median and mean ms a frame (wall clock), the
// process's CPU time in render() (all threads: on a loaded machine it leaves
// out the time others took; for llvmpipe it adds up its threads), the ratios
// soft / llvmpipe of these, and the machine.
//
//   facet-particle-frame-bench [--frames N] [--warmup K] [--particles N] [--size WxH]
//                              [--backends soft,gles2] [--llvmpipe-threads N] [--png DIR]
//
// The GLES2 backend runs with LIBGL_ALWAYS_SOFTWARE=1, GALLIUM_DRIVER=llvmpipe,
// MESA_GLES_VERSION_OVERRIDE=2.0 and EGL_PLATFORM=surfaceless unless the
// environment sets them; llvmpipe's rasterizer threads are LP_NUM_THREADS
// (unset: one per core), which --llvmpipe-threads sets. The software backend
// renders on one thread (visibility full). A build without the GLES2 backend,
// or a machine without EGL, prints that gles2 was skipped. --png DIR writes
// each backend's last frame as DIR/particles-soft.png, DIR/particles-gles2.png.
// Exit status: 0, 2 for a bad command line, 3 when a backend fails a frame.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/common/tool_backend.h"
#include "runtime/backend/image.h"
#include "runtime/math/real.h"
#include "runtime/particles/particle_geometry.h"
#include "runtime/particles/scene_particles.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"
#if FACET_PARTICLE_FRAME_PNG
#include "backends/display/png/png_io.h"
#endif

namespace facet {
namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// CPU time of the whole process (every thread: llvmpipe's rasterizer threads
// too), in ms; on a busy machine it leaves out the time other processes took.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

struct Options {
  std::uint32_t frames = 60;
  std::uint32_t warmup = 10;
  std::uint32_t particles = 10000;
  std::string size = "800x480";
  std::string backends = "soft,gles2";
  int llvmpipe_threads = -1;
  std::string png;
};

ParticleSystemDesc frame_desc(std::uint32_t count) {
  ParticleSystemDesc d;
  d.label = "frame bench";
  d.capacity = count;
  d.seed = 2024;
  d.emitter.shape = BoxShape{{6.5f, 3.8f, 2.0f}};
  d.emitter.bursts = {Burst{0.0f, count, 1, 1.0f}};
  d.emitter.spread = 3.14159265f;  // every direction
  d.emitter.speed = {0.05f, 0.25f};
  d.emitter.life = {1000.0f, 1000.0f};
  d.emitter.size = {0.05f, 0.07f};
  d.emitter.color = {{0.30f, 0.12f, 0.04f, 1.0f}, {0.45f, 0.30f, 0.10f, 1.0f}};
  d.affectors = {DragAffector{0.2f}};
  d.render.blend = ParticleBlend::additive;
  d.render.sprite = ParticleSprite::soft_dot;
  return d;
}

// One node, the emitter, at the origin.
Scene particle_scene(std::uint32_t count) {
  Scene scene;
  scene.particle_emitters.push_back(frame_desc(count));
  scene.nodes.resize(1);
  scene.nodes[0].name = "emitter";
  scene.nodes[0].particle_emitter = 0;
  scene.scenes.push_back({"main", {0}});
  (void)link_node_hierarchy(scene);
  update_world_transforms(scene);
  return scene;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}
double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

struct BackendRun {
  std::string backend;
  std::string detail;  // the renderer
  bool ran = false;
  std::string skipped;  // why not
  std::vector<double> sim, build, render, render_cpu;
  std::uint32_t living = 0;
  std::uint64_t pixels = 0;
};

std::string field(const std::string& fields, const std::string& key) {
  const std::string k = key + "=\"";
  const std::size_t at = fields.find(k);
  if (at == std::string::npos) return "";
  const std::size_t end = fields.find('"', at + k.size());
  return fields.substr(at + k.size(), end == std::string::npos ? std::string::npos : end - at - k.size());
}

// Renders the warm-up and timed frames on one backend; false when a frame failed.
bool run_backend(const std::string& name, const Options& o, std::int32_t width, std::int32_t height, BackendRun& out) {
  out.backend = name;
  Result<std::unique_ptr<Backend>> made = apps::create_backend(name);
  if (!made) {
    out.skipped = made.error().message;
    return true;
  }
  Backend& backend = **made;
  if (name == "gles2") out.detail = field(apps::gles2_info_fields(backend), "renderer");
  if (name == "soft") out.detail = real_is_fixed ? "Q16.16 fixed point, 1 thread" : "float, 1 thread";

  Scene scene = particle_scene(o.particles);
  Result<SceneParticles> particles = SceneParticles::create(scene, 0);
  if (!particles) {
    std::fprintf(stderr, "facet-particle-frame-bench: %s\n", particles.error().message.c_str());
    return false;
  }
  RenderFrontEnd front(backend);
  if (Status s = front.upload(scene, 0); !s) {
    std::fprintf(stderr, "facet-particle-frame-bench: %s: upload: %s\n", name.c_str(), s.message().c_str());
    return false;
  }
  if (Status s = front.upload_particles(*particles); !s) {
    std::fprintf(stderr, "facet-particle-frame-bench: %s: upload_particles: %s\n", name.c_str(), s.message().c_str());
    return false;
  }
  // The standalone build: geometry and a dynamic mesh of our own, as ParticleDraws makes them.
  const ParticleSystem& system = particles->systems()[0].system;
  ParticleGeometry geometry;
  geometry.allocate(o.particles, ParticleRenderMode::billboard);
  MeshDesc mesh_desc;
  mesh_desc.vertex_count = geometry.vertex_capacity();
  mesh_desc.positions = geometry.positions();
  mesh_desc.colors = geometry.colors();
  mesh_desc.texcoords = geometry.texcoords();
  mesh_desc.indices16 = geometry.indices16().empty() ? nullptr : geometry.indices16().data();
  mesh_desc.indices32 = geometry.indices32().empty() ? nullptr : geometry.indices32().data();
  mesh_desc.index_count = static_cast<std::uint32_t>(geometry.indices16().size() + geometry.indices32().size());
  mesh_desc.dynamic = true;
  mesh_desc.label = "bench build";
  Result<MeshHandle> mesh = backend.create_mesh(mesh_desc);
  if (!mesh) {
    std::fprintf(stderr, "facet-particle-frame-bench: %s: create_mesh: %s\n", name.c_str(),
                 mesh.error().message.c_str());
    return false;
  }

  Result<Image> image = Image::create(width, height, PixelFormat::xrgb8888);
  if (!image) {
    std::fprintf(stderr, "facet-particle-frame-bench: %s\n", image.error().message.c_str());
    return false;
  }
  RenderTarget target;
  target.color = image->surface();
  target.depth.format = DepthFormat::d32;
  FrameDesc frame;
  frame.camera.view = glm::lookAt(glm::vec3(0, 0, 8), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  frame.camera.projection =
      glm::perspective(glm::radians(60.0f), static_cast<float>(width) / static_cast<float>(height), 0.1f, 100.0f);

  const Ticks frame_ticks = ticks_per_second / 60;
  bool ok = true;
  for (std::uint32_t i = 0; i < o.warmup + o.frames && ok; ++i) {
    const Clock::time_point t0 = Clock::now();
    particles->advance_to(scene, Ticks(i + 1) * frame_ticks);
    const Clock::time_point t1 = Clock::now();
    MeshUpdateDesc update;
    update.vertex_count = geometry.build(system, frame.camera.view);
    update.positions = geometry.positions();
    update.colors = geometry.colors();
    update.texcoords = geometry.texcoords();
    if (Status s = backend.update_mesh(*mesh, update); !s) {
      std::fprintf(stderr, "facet-particle-frame-bench: %s: update_mesh: %s\n", name.c_str(), s.message().c_str());
      ok = false;
      break;
    }
    const Clock::time_point t2 = Clock::now();
    const double cpu2 = process_cpu_ms();
    if (Status s = front.render(target, frame); !s) {
      std::fprintf(stderr, "facet-particle-frame-bench: %s: render: %s\n", name.c_str(), s.message().c_str());
      ok = false;
      break;
    }
    const Clock::time_point t3 = Clock::now();
    const double cpu3 = process_cpu_ms();
    if (i >= o.warmup) {
      out.sim.push_back(ms_between(t0, t1));
      out.build.push_back(ms_between(t1, t2));
      out.render.push_back(ms_between(t2, t3));
      out.render_cpu.push_back(cpu3 - cpu2);
    }
  }
  out.living = system.pool().count;
  out.pixels = backend.stats().pixels_written;
  backend.destroy_mesh(*mesh);
  if (!ok) return false;
  out.ran = true;
#if FACET_PARTICLE_FRAME_PNG
  if (!o.png.empty()) {
    std::error_code error;
    std::filesystem::create_directories(o.png, error);
    const std::string path = o.png + "/particles-" + name + ".png";
    if (Status s = write_png(path, image->surface()); !s) {
      std::fprintf(stderr, "facet-particle-frame-bench: %s\n", s.message().c_str());
    } else {
      std::printf("wrote %s\n", path.c_str());
    }
  }
#endif
  return true;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0 || line.rfind("Model", 0) == 0 || line.rfind("Hardware", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

int bench(const Options& o) {
  int width = 0, height = 0;
  char x = 0;
  std::istringstream size(o.size);
  if (!(size >> width >> x >> height) || x != 'x' || width < 1 || height < 1 || width > 8192 || height > 8192) {
    std::fprintf(stderr, "facet-particle-frame-bench: --size '%s' is not WIDTHxHEIGHT\n", o.size.c_str());
    return 2;
  }
  if (o.frames == 0 || o.particles == 0 || o.particles > max_particle_capacity) {
    std::fprintf(stderr, "facet-particle-frame-bench: --frames must be at least 1, --particles 1..%u\n",
                 max_particle_capacity);
    return 2;
  }
#if !FACET_PARTICLE_FRAME_PNG
  if (!o.png.empty()) {
    std::fprintf(stderr, "facet-particle-frame-bench: --png needs a build with the PNG writer (FACET_WITH_PNG)\n");
    return 2;
  }
#endif
  std::vector<std::string> names;
  std::stringstream list(o.backends);
  for (std::string name; std::getline(list, name, ',');) {
    if (name != "soft" && name != "gles2") {
      std::fprintf(stderr, "facet-particle-frame-bench: unknown backend '%s' (soft, gles2)\n", name.c_str());
      return 2;
    }
    names.push_back(name);
  }
  // Mesa's software rasterizer, held to ES 2.0, headless; the environment wins.
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  setenv("MESA_GLES_VERSION_OVERRIDE", "2.0", 0);
  setenv("EGL_PLATFORM", "surfaceless", 0);
  if (o.llvmpipe_threads >= 0) setenv("LP_NUM_THREADS", std::to_string(o.llvmpipe_threads).c_str(), 1);
  const char* lp_threads = std::getenv("LP_NUM_THREADS");

  std::printf("machine: %u cores (nproc), %s\n", std::thread::hardware_concurrency(), cpu_model().c_str());
  std::printf("scene: %u additive billboard particles at %dx%d, %u warm-up + %u timed frames of 1/60 s (2 steps)\n",
              o.particles, width, height, o.warmup, o.frames);
  std::vector<BackendRun> results(names.size());
  int status = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!run_backend(names[i], o, width, height, results[i])) status = 3;
  }
  std::printf(
      "\n| backend | renderer | particles | pixels | sim ms | build+update_mesh ms | render() ms | render() - build ms "
      "| render() CPU ms |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  const BackendRun* soft = nullptr;
  const BackendRun* gles2 = nullptr;
  for (const BackendRun& r : results) {
    if (!r.ran) {
      if (!r.skipped.empty()) std::printf("| %s | skipped: %s | | | | | | | |\n", r.backend.c_str(), r.skipped.c_str());
      continue;
    }
    std::string renderer = r.detail;
    if (r.backend == "gles2")
      renderer += std::string(", LP_NUM_THREADS=") + (lp_threads ? lp_threads : "unset (one per core)");
    const double sim = median(r.sim), build = median(r.build), render = median(r.render);
    const std::string pixels = r.backend == "soft" ? std::to_string(r.pixels) : "-";
    std::printf("| %s | %s | %u | %s | %.3f (mean %.3f) | %.3f (mean %.3f) | %.3f (mean %.3f) | %.3f | %.3f |\n",
                r.backend.c_str(), renderer.c_str(), r.living, pixels.c_str(), sim, mean(r.sim), build, mean(r.build),
                render, mean(r.render), render - build, median(r.render_cpu));
    if (r.backend == "soft") soft = &r;
    if (r.backend == "gles2") gles2 = &r;
  }
  std::printf(
      "\nms are medians over the timed frames (means in brackets), wall clock; render() CPU ms is the process's\n"
      "CPU time in render(), every thread (llvmpipe's too). pixels: the soft backend's last frame (GL counts none).\n");
  for (const BackendRun& r : results)
    if (!r.ran && !r.skipped.empty()) std::printf("gles2 skipped: %s\n", r.skipped.c_str());
  if (soft && gles2) {
    const double s = median(soft->render), g = median(gles2->render);
    const double sb = s - median(soft->build), gb = g - median(gles2->build);
    std::printf("ratio soft / llvmpipe: render() %.2f, render() less the build %.2f, render() CPU time %.2f\n", s / g,
                sb / gb, median(soft->render_cpu) / median(gles2->render_cpu));
  }
  return status;
}

int run(int argc, char** argv) {
  CLI::App app{
      "Times 10,000 additive particles through the render front end, software backend against GLES2 on "
      "Mesa llvmpipe.",
      "facet-particle-frame-bench"};
  Options o;
  app.add_option("--frames", o.frames, "timed frames")->capture_default_str();
  app.add_option("--warmup", o.warmup, "untimed frames before them")->capture_default_str();
  app.add_option("--particles", o.particles, "particles (all alive)")->capture_default_str();
  app.add_option("--size", o.size, "image size WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--backends", o.backends, "comma-separated: soft, gles2")->capture_default_str();
  app.add_option("--llvmpipe-threads", o.llvmpipe_threads, "LP_NUM_THREADS for llvmpipe (-1: the environment's)")
      ->capture_default_str();
  app.add_option("--png", o.png, "write each backend's last frame to DIR/particles-BACKEND.png");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int cli_status = app.exit(e);
    return cli_status == 0 ? 0 : 2;
  }
  return bench(o);
}

}  // namespace
}  // namespace facet

int main(int argc, char** argv) { return facet::run(argc, argv); }
