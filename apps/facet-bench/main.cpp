// facet-bench: renders a built-in scene for N frames and prints one line of
// key=value timings, for scripts and for comparing with the peer study
// (SOFT-PEERS.md §1 times the SPHERE10K scene: 10 warm-up + 100 timed frames).
//
//   facet-bench [SCENE] [--backend soft] [--size WxH] [--frames N] [--format F] [--warmup K]
//
//   facet-bench scene=sphere10k backend=soft size=800x480 format=XRGB8888 frames=100
//     warmup=10 load_ms=.. first_frame_ms=.. median_ms=.. min_ms=.. fps=..
//     triangles=.. pixels=..
//
// load_ms: creating the backend and the scene's resources. first_frame_ms: the
// first frame rendered (the first warm-up frame; the first timed one if there is
// no warm-up), which includes sizing the backend's buffers. median_ms, min_ms and
// fps (1000 / median) cover the timed frames only. triangles (rasterized, after
// culling and clipping) and pixels (written) are the last frame's backend stats.
// Exit statuses as for every facet-* tool (apps/common/exit_status.h).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "apps/common/demo_scene.h"
#include "apps/common/exit_status.h"
#include "apps/common/tool_options.h"
#include "runtime/render/image.h"

namespace facet::apps {
namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string scene = "sphere10k";
  std::string backend = "soft";
  std::string size = "800x480";
  std::string format = "XRGB8888";
  std::uint32_t frames = 100;
  std::uint32_t warmup = 10;
};

double ms_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

int fail(ExitStatus status, const std::string& message) {
  std::fprintf(stderr, "facet-bench: %s\n", message.c_str());
  return exit_code(status);
}

struct Timings {
  double load_ms = 0;
  double first_frame_ms = 0;
  std::vector<double> frame_ms;  // timed frames only
  BackendStats last_stats;
};

// Renders the warm-up and the timed frames; frame numbers restart at 0 for the
// timed frames so that, with --frames 100, they are exactly one turn of sphere10k.
Status run_frames(DemoInstance& scene, Backend& backend, const RenderTarget& target, const Options& o,
                  Timings& timings) {
  timings.frame_ms.reserve(o.frames);
  for (std::uint32_t i = 0; i < o.warmup + o.frames; ++i) {
    const bool timed = i >= o.warmup;
    const Clock::time_point start = Clock::now();
    if (Status s = scene.render(target, timed ? i - o.warmup : i); !s) return s;
    const double ms = ms_between(start, Clock::now());
    if (i == 0) timings.first_frame_ms = ms;
    if (timed) timings.frame_ms.push_back(ms);
  }
  timings.last_stats = backend.stats();
  return {};
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

void print_line(const Options& o, PixelFormat format, Size size, const Timings& t) {
  const double median_ms = median(t.frame_ms);
  const double min_ms = *std::min_element(t.frame_ms.begin(), t.frame_ms.end());
  std::printf(
      "facet-bench scene=%s backend=%s size=%dx%d format=%s frames=%u warmup=%u load_ms=%.3f first_frame_ms=%.3f "
      "median_ms=%.3f min_ms=%.3f fps=%.1f triangles=%llu pixels=%llu\n",
      o.scene.c_str(), o.backend.c_str(), size.width, size.height, pixel_format_name(format), o.frames, o.warmup,
      t.load_ms, t.first_frame_ms, median_ms, min_ms, median_ms > 0 ? 1000.0 / median_ms : 0.0,
      static_cast<unsigned long long>(t.last_stats.triangles_rasterized),
      static_cast<unsigned long long>(t.last_stats.pixels_written));
}

int bench(const Options& o) {
  const DemoScene* scene = find_demo_scene(o.scene);
  if (!scene)
    return fail(ExitStatus::bad_command_line, "unknown scene '" + o.scene + "' (scenes: " + demo_scene_names() + ")");
  const std::optional<Size> size = parse_size(o.size);
  if (!size)
    return fail(ExitStatus::bad_command_line, "--size '" + o.size + "' is not WIDTHxHEIGHT with each in 1..8192");
  const std::optional<PixelFormat> format = parse_render_format(o.format);
  if (!format)
    return fail(ExitStatus::bad_command_line,
                "unknown --format '" + o.format + "' (formats: " + render_format_names() + ")");
  if (o.frames == 0) return fail(ExitStatus::bad_command_line, "--frames must be at least 1");

  Timings timings;
  const Clock::time_point load_start = Clock::now();
  Result<std::unique_ptr<Backend>> backend = create_backend(o.backend);
  if (!backend) {
    const ExitStatus status = backend.code() == ErrorCode::invalid_argument ? ExitStatus::bad_command_line
                                                                            : ExitStatus::backend_unavailable;
    return fail(status, backend.error().message);
  }
  Result<std::unique_ptr<DemoInstance>> instance = scene->load(**backend);
  if (!instance) return fail(ExitStatus::unrenderable_input, "scene '" + o.scene + "': " + instance.error().message);
  timings.load_ms = ms_between(load_start, Clock::now());

  Result<Image> image = Image::create(size->width, size->height, *format);
  if (!image) return fail(ExitStatus::unrenderable_input, image.error().message);
  RenderTarget target;
  target.color = image->surface();
  if (Status s = run_frames(**instance, **backend, target, o, timings); !s)
    return fail(exit_status_for(s.code()), "scene '" + o.scene + "': " + s.message());
  print_line(o, *format, *size, timings);
  return exit_code(ExitStatus::success);
}

int run(int argc, char** argv) {
  CLI::App app{"Times a built-in facet scene and prints one key=value line.", "facet-bench"};
  Options o;
  app.add_option("scene", o.scene, "built-in scene: " + demo_scene_names())->capture_default_str();
  app.add_option("--backend", o.backend, "renderer: soft (gles2 comes later)")->capture_default_str();
  app.add_option("--size", o.size, "image size WIDTHxHEIGHT, each 1..8192")->capture_default_str();
  app.add_option("--frames", o.frames, "timed frames")->capture_default_str();
  app.add_option("--warmup", o.warmup, "untimed frames before them")->capture_default_str();
  app.add_option("--format", o.format, "pixel format: " + render_format_names())->capture_default_str();
  app.footer(
      "Exit status: 0 success, 2 bad command line, 3 scene that cannot be rendered,\n"
      "5 backend unavailable.");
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

int main(int argc, char** argv) { return facet::apps::run(argc, argv); }
