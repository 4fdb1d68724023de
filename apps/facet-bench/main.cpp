// facet-bench: renders a built-in scene or a glTF 2.0 file for N frames and prints
// one line of key=value timings, for scripts and for comparing with the peer study
// (SOFT-PEERS.md §1 times the SPHERE10K scene: 10 warm-up + 100 timed frames).
//
//   facet-bench [SCENE] [--backend soft|gles2] [--size WxH] [--frames N] [--format F] [--warmup K]
//               [--visibility full|band:N|scanline[:N]] [--threads N] [--aa none|2x2|4x4] [--depth d32|d16]
//               [--max-texture N] [--texture-storage rgba8888|rgb565]
//
// SCENE is a glTF file when it ends in .gltf or .glb or names an existing file, and
// a built-in scene otherwise. A file is drawn as facet-render draws it with no
// --camera or --scene (apps/common/gltf_view.h: its default scene, its first camera
// node or the framing camera, its lights or the headlight), and scene=<path>.
//
//   facet-bench scene=sphere10k backend=soft size=800x480 format=XRGB8888 frames=100
//     warmup=10 visibility=full threads=1 aa=none load_ms=.. first_frame_ms=.. median_ms=..
//     min_ms=.. fps=.. triangles=.. pixels=.. memory_bytes=..
//     [max_texture=.. texture_storage=.. budget_bytes=..]
//
// load_ms: creating the backend and the scene's resources (for a file, loading it
// too; its warnings go to stderr). first_frame_ms: the first frame rendered (the
// first warm-up frame; the first timed one if there is no warm-up), which includes
// sizing the backend's buffers. median_ms, min_ms and
// fps (1000 / median) cover the timed frames only. triangles (rasterized, after
// culling and clipping) and pixels (written) are the last frame's backend stats;
// memory_bytes what the backend holds for rendering (apps/common/tool_backend.h:
// soft: SoftMemory, its buffers and scratch; gles2: Gles2Info::gpu_bytes +
// resource_copy_bytes, which count the scene's buffers and textures too).
// --visibility, --threads and --aa are facet-render's: the band modes render
// into band buffers copied to the image as each band is done. So are a file's
// texture budget (--max-texture, default 1024; --texture-storage, default
// rgba8888: apps/common/texture_budget.h), printed after memory_bytes, and
// freeing the decoded images once the backend holds its copy.
//
// --backend gles2 prints the same line. A frame there is begin_frame, the draws
// and end_frame, which reads the framebuffer back into the image (so each
// timed frame waits for GL to finish it). GL counts neither the triangles it
// culled nor the pixels it wrote, so triangles= and pixels= are 0. The driver
// is Mesa's choice (LIBGL_ALWAYS_SOFTWARE=1, GALLIUM_DRIVER=llvmpipe|softpipe,
// LP_NUM_THREADS; scripts/bench-gles2.sh). --visibility and --threads are the
// software backend's and are refused with gles2 (exit 2); no EGL/GL ES 2.0 on
// the machine is exit 5, naming the EGL call that failed.
// Exit statuses as for every facet-* tool (apps/common/exit_status.h).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/common/demo_scene.h"
#include "apps/common/exit_status.h"
#include "apps/common/frame_timing.h"
#include "apps/common/gltf_view.h"
#include "apps/common/texture_budget.h"
#include "apps/common/tool_backend.h"
#include "apps/common/tool_main.h"
#include "apps/common/tool_options.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/image.h"
#include "runtime/scene/image_release.h"

namespace facet::apps {
namespace {

using Clock = FrameClock;

struct Options {
  std::string scene = "sphere10k";
  std::string backend = "soft";
  std::string size = "800x480";
  std::string format = "XRGB8888";
  std::uint32_t frames = 100;
  std::uint32_t warmup = 10;
  std::string visibility = "full";
  std::uint32_t threads = 1;
  std::string aa = "none";
  std::string depth = "d32";
  std::uint32_t max_texture = tool_max_texture;
  std::string texture_storage = tool_texture_storage;
};

int fail(ExitStatus status, const std::string& message) {
  std::fprintf(stderr, "facet-bench: %s\n", message.c_str());
  return exit_code(status);
}

// The times, and the backend's stats and memory after the last frame, taken
// while the scene's resources are alive (the GLES2 backend's memory counts them).
struct Timings : FrameTimes {
  BackendStats last_stats;
  std::size_t memory_bytes = 0;
  std::string texture_fields;  // a file's texture budget (texture_budget_fields), else empty
};

// Renders the warm-up and the timed frames, each by render_frame(frame number);
// frame numbers restart at 0 for the timed frames so that, with --frames 100, they
// are exactly one turn of sphere10k.
template <class RenderFrame>
Status run_frames(RenderFrame&& render_frame, Backend& backend, const Options& o, Timings& timings) {
  timings.frame_ms.reserve(o.frames);
  for (std::uint32_t i = 0; i < o.warmup + o.frames; ++i) {
    const bool timed = i >= o.warmup;
    const Clock::time_point start = Clock::now();
    if (Status s = render_frame(timed ? i - o.warmup : i); !s) return s;
    const double ms = ms_between(start, Clock::now());
    if (i == 0) timings.first_frame_ms = ms;
    if (timed) timings.frame_ms.push_back(ms);
  }
  timings.last_stats = backend.stats();
  timings.memory_bytes = backend_memory_bytes(backend);
  return {};
}

void print_line(const Options& o, PixelFormat format, Size size, const Timings& t) {
  std::printf(
      "facet-bench scene=%s backend=%s size=%dx%d format=%s frames=%u warmup=%u visibility=%s threads=%u aa=%s %s "
      "triangles=%llu pixels=%llu memory_bytes=%zu%s%s\n",
      o.scene.c_str(), o.backend.c_str(), size.width, size.height, pixel_format_name(format), o.frames, o.warmup,
      o.visibility.c_str(), o.threads, o.aa.c_str(), timing_fields(t).c_str(),
      static_cast<unsigned long long>(t.last_stats.triangles_rasterized),
      static_cast<unsigned long long>(t.last_stats.pixels_written), t.memory_bytes, t.texture_fields.empty() ? "" : " ",
      t.texture_fields.c_str());
}

bool is_gltf_path(const std::string& scene) {
  const std::filesystem::path path(scene);
  std::error_code error;
  return path.extension() == ".gltf" || path.extension() == ".glb" || std::filesystem::is_regular_file(path, error);
}

// What the command line asks for, once every value is checked.
struct Request {
  const DemoScene* demo = nullptr;  // nullptr: the glTF file o.scene
  Size size;
  PixelFormat format = PixelFormat::xrgb8888;
  VisibilityOption visibility;
  AntiAliasing anti_aliasing = AntiAliasing::none;
  DepthFormat depth = DepthFormat::d32;
};

// The checks CLI11 does not do.
Result<Request> check(const Options& o) {
  Request request;
  if (!is_gltf_path(o.scene)) {
    request.demo = find_demo_scene(o.scene);
    if (!request.demo) return bad_option("unknown scene '" + o.scene + "' (scenes: " + demo_scene_names() + ")");
  }
  const std::optional<Size> size = parse_size(o.size);
  if (!size) return bad_option("--size '" + o.size + "' is not WIDTHxHEIGHT with each in 1..8192");
  request.size = *size;
  const std::optional<PixelFormat> format = parse_render_format(o.format);
  if (!format) return bad_option("unknown --format '" + o.format + "' (formats: " + render_format_names() + ")");
  request.format = *format;
  if (o.frames == 0) return bad_option("--frames must be at least 1");
  const std::optional<VisibilityOption> visibility = parse_visibility(o.visibility);
  if (!visibility) return bad_option("--visibility '" + o.visibility + "' is not full, band:N or scanline[:N]");
  request.visibility = *visibility;
  if (o.threads < 1 || o.threads > 16) return bad_option("--threads must be 1..16");
  if (o.backend != "soft" && (visibility->mode != soft::Visibility::full || o.threads > 1))
    return bad_option("--visibility and --threads are options of the soft backend, not of --backend " + o.backend);
  if (o.threads > 1 && visibility->mode == soft::Visibility::full)
    return bad_option("--threads renders bands at once: it needs --visibility band:N or scanline");
  const std::optional<AntiAliasing> aa = parse_anti_aliasing(o.aa);
  if (!aa) return bad_option("--aa '" + o.aa + "' is not none, 2x2 or 4x4");
  request.anti_aliasing = *aa;
  const std::optional<DepthFormat> depth = parse_depth_format(o.depth);
  if (!depth) return bad_option("--depth '" + o.depth + "' is not d32 or d16");
  request.depth = *depth;
  return request;
}

// Loads, draws and times the frames of the built-in scene or of the file.
Status time_scene(const Options& o, const Request& request, Backend& backend, const RenderTarget& target,
                  Clock::time_point load_start, Timings& timings) {
  if (request.demo) {
    Result<std::unique_ptr<DemoInstance>> instance = request.demo->load(backend);
    if (!instance) return make_error(instance.code(), "scene '" + o.scene + "': " + instance.error().message);
    timings.load_ms = ms_between(load_start, Clock::now());
    DemoInstance& scene = **instance;
    scene.anti_aliasing = request.anti_aliasing;
    return run_frames([&](std::uint32_t frame) { return scene.render(target, frame); }, backend, o, timings);
  }
  GltfLoadOptions load;
  load.textures.max_size = o.max_texture;
  load.textures.storage = *parse_texture_storage(o.texture_storage);  // CLI11 checked the name
  Result<LoadedScene> loaded = load_gltf(o.scene, load);
  if (!loaded) return loaded.status();
  for (const std::string& warning : loaded->warnings)
    std::fprintf(stderr, "facet-bench: warning: %s\n", warning.c_str());
  GltfView view(backend);
  const float aspect = static_cast<float>(request.size.width) / static_cast<float>(request.size.height);
  GltfViewOptions options;
  options.anti_aliasing = request.anti_aliasing;
  if (Status s = view.prepare(loaded->scene, options, aspect); !s)
    return make_error(s.code(), o.scene + ": " + s.message());
  // The backend holds its own copy of every texture now, as in facet-render.
  release_image_pixels(loaded->scene);
  timings.texture_fields = texture_budget_fields(load);
  timings.load_ms = ms_between(load_start, Clock::now());
  // The file has no animation yet: every frame is the same.
  return run_frames([&](std::uint32_t) { return view.render(target); }, backend, o, timings);
}

int bench(const Options& o) {
  const Result<Request> request = check(o);
  if (!request) return fail(exit_status_for(request.code(), ToolStep::command_line), request.error().message);

  Result<Image> image = Image::create(request->size.width, request->size.height, request->format);
  if (!image) return fail(ExitStatus::unrenderable_input, image.error().message);
  RenderTarget target;
  target.color = image->surface();
  const RotatedOutput output{image->surface(), Rotation::none, request->size.width, request->size.height};
  soft::SoftBackendDesc desc;
  desc.visibility = request->visibility.mode;
  desc.band_lines = request->visibility.band_lines;
  desc.threads = o.threads;
  desc.flush = soft::flush_to_output;
  desc.flush_user = const_cast<RotatedOutput*>(&output);
  if (desc.visibility != soft::Visibility::full) target.color.pixels = nullptr;
  target.depth.format = request->depth;

  Timings timings;
  const Clock::time_point load_start = Clock::now();
  Result<std::unique_ptr<Backend>> backend = create_backend(o.backend, desc);
  if (!backend) return fail(exit_status_for(backend.code(), ToolStep::backend), backend.error().message);
  if (Status s = time_scene(o, *request, **backend, target, load_start, timings); !s)
    return fail(exit_status_for(s.code()), s.message());
  print_line(o, request->format, request->size, timings);
  return exit_code(ExitStatus::success);
}

int run(int argc, char** argv) {
  CLI::App app{"Times a glTF file or a built-in facet scene and prints one key=value line.", "facet-bench"};
  Options o;
  app.add_option("scene", o.scene, "glTF file (.gltf, .glb) or built-in scene: " + demo_scene_names())
      ->capture_default_str();
  app.add_option("--backend", o.backend, "renderer: soft, or gles2 (OpenGL ES 2.0 on a headless EGL context)")
      ->capture_default_str();
  app.add_option("--size", o.size, "image size WIDTHxHEIGHT, each 1..8192")->capture_default_str();
  app.add_option("--frames", o.frames, "timed frames")->capture_default_str();
  app.add_option("--warmup", o.warmup, "untimed frames before them")->capture_default_str();
  app.add_option("--format", o.format, "pixel format: " + render_format_names())->capture_default_str();
  app.add_option("--visibility", o.visibility, "soft backend: full, band:N or scanline[:N]")->capture_default_str();
  app.add_option("--threads", o.threads, "soft backend, band and scanline modes: bands at once, 1..16")
      ->capture_default_str();
  app.add_option("--aa", o.aa, "anti-aliasing: none, 2x2 or 4x4")->capture_default_str();
  app.add_option("--depth", o.depth, "depth buffer: d32 or d16 bits a pixel")->capture_default_str();
  app.add_option("--max-texture", o.max_texture,
                 "glTF: largest texture edge kept; larger images are halved until they fit")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  app.add_option("--texture-storage", o.texture_storage, "glTF: how textures are stored, rgba8888 or rgb565")
      ->check(CLI::IsMember({"rgba8888", "rgb565"}))
      ->capture_default_str();
  app.footer(
      "A SCENE ending in .gltf or .glb, or naming a file, is a glTF file, drawn with\n"
      "facet-render's default camera and lights.\n"
      "Exit status: 0 success, 2 bad command line, 3 scene that cannot be loaded or\n"
      "rendered, 5 backend unavailable (gles2: not in this build, or no EGL/OpenGL ES 2.0\n"
      "on this machine).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError with exit code 0; every real parse error is a bad command line.
    const int cli_status = app.exit(e);
    return cli_status == 0 ? exit_code(ExitStatus::success) : exit_code(ExitStatus::bad_command_line);
  }
  return bench(o);
}

}  // namespace
}  // namespace facet::apps

int main(int argc, char** argv) { return facet::apps::run_guarded("facet-bench", facet::apps::run, argc, argv); }
