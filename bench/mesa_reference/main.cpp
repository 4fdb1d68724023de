// facet-mesa-reference: the Mesa peer of the software backend (issue 5's speed and
// picture bar). It draws a glTF file as facet-render does (apps/common/gltf_view.h:
// scene, camera and lights by the same rules) through Mesa's OpenGL ES 2.0 (EGL
// surfaceless, an offscreen FBO, shaders.h doing facet's material maths), times N
// frames with glFinish each, writes the last one as PNG and prints one key=value
// line like facet-bench's. It is a peer measurement, not a facet backend: see
// bench/mesa_reference/README.md.
//
//   facet-mesa-reference SCENE.gltf|SCENE.glb [--out FILE.png] [--size WxH] [--frames N]
//                        [--warmup K] [--scene N] [--camera N] [--background RRGGBB[AA]] [--linear]
//
//   facet-mesa-reference scene=.. renderer="llvmpipe (LLVM 15.0.6, 256 bits)" size=800x480 frames=100
//     warmup=10 linear=0 load_ms=.. first_frame_ms=.. median_ms=.. min_ms=.. fps=..
//
// load_ms: loading the file, creating the context and uploading; a frame is clear,
// uniforms, every draw and glFinish. Exit statuses are apps/common/exit_status.h's:
// 5 (backend unavailable) when EGL or GLES2 cannot start, naming the failed call.
#include <CLI/CLI.hpp>
#include <GLES2/gl2.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "apps/common/color_option.h"
#include "apps/common/exit_status.h"
#include "apps/common/frame_timing.h"
#include "apps/common/gltf_view.h"
#include "apps/common/tool_options.h"
#include "backends/display/png/png_io.h"
#include "bench/mesa_reference/egl_context.h"
#include "bench/mesa_reference/gl_scene.h"
#include "runtime/assets/gltf/gltf_loader.h"

namespace facet::mesa_reference {
namespace {

using apps::ExitStatus;
using apps::ms_between;
using Clock = apps::FrameClock;

struct Options {
  std::string gltf_path;
  std::string out;
  std::string size = "800x480";
  std::uint32_t frames = 100;
  std::uint32_t warmup = 10;
  std::optional<std::uint32_t> scene;
  std::optional<std::uint32_t> camera;
  std::string background = "000000";
  bool linear = false;
};

using Timings = apps::FrameTimes;

int fail(ExitStatus status, const std::string& message) {
  std::fprintf(stderr, "facet-mesa-reference: %s\n", message.c_str());
  return apps::exit_code(status);
}

// The frame facet-render would draw: GltfView::prepare's choices, without a backend.
Result<FrameDesc> choose_frame(const Scene& scene, const apps::GltfViewOptions& view, float aspect,
                               std::uint32_t& scene_index) {
  const Result<std::uint32_t> index = apps::choose_scene(scene, view.scene);
  if (!index) return index.error();
  const Result<CameraDesc> camera = apps::choose_camera(scene, *index, view.camera, aspect);
  if (!camera) return camera.error();
  scene_index = *index;
  FrameDesc frame;
  frame.clear.color_value = view.background;
  frame.camera = *camera;
  frame.lights = apps::choose_lights(scene, *index, *camera).lights;
  return frame;
}

void run_frames(const GlScene& gl, const FrameDesc& frame, const Options& o, Timings& timings) {
  timings.frame_ms.reserve(o.frames);
  for (std::uint32_t i = 0; i < o.warmup + o.frames; ++i) {
    const Clock::time_point start = Clock::now();
    gl.draw(frame);
    glFinish();
    const double ms = ms_between(start, Clock::now());
    if (i == 0) timings.first_frame_ms = ms;
    if (i >= o.warmup) timings.frame_ms.push_back(ms);
  }
}

void print_line(const Options& o, const std::string& renderer, apps::Size size, const Timings& t) {
  std::printf("facet-mesa-reference scene=%s renderer=\"%s\" size=%dx%d frames=%u warmup=%u linear=%d %s\n",
              o.gltf_path.c_str(), renderer.c_str(), size.width, size.height, o.frames, o.warmup, o.linear ? 1 : 0,
              apps::timing_fields(t).c_str());
}

// Everything after the command line: load, start GL, upload, time, write.
int reference(const Options& o, apps::Size size, const apps::GltfViewOptions& view) {
  const Clock::time_point load_start = Clock::now();
  Result<LoadedScene> loaded = load_gltf(o.gltf_path);
  if (!loaded) return fail(apps::exit_status_for(loaded.code()), loaded.error().message);
  for (const std::string& warning : loaded->warnings)
    std::fprintf(stderr, "facet-mesa-reference: warning: %s\n", warning.c_str());
  std::uint32_t scene_index = 0;
  const float aspect = static_cast<float>(size.width) / static_cast<float>(size.height);
  const Result<FrameDesc> frame = choose_frame(loaded->scene, view, aspect, scene_index);
  if (!frame) return fail(ExitStatus::unrenderable_input, o.gltf_path + ": " + frame.error().message);

  Result<std::unique_ptr<EglContext>> context = EglContext::create(size.width, size.height);
  if (!context) return fail(ExitStatus::backend_unavailable, "no OpenGL ES 2.0 through EGL: " + context.error().message);
  GlSceneOptions gl_options;
  gl_options.linear = o.linear;
  gl_options.uint_indices = (*context)->has_extension("GL_OES_element_index_uint");
  Result<std::unique_ptr<GlScene>> gl = GlScene::upload(loaded->scene, scene_index, gl_options);
  if (!gl) return fail(apps::exit_status_for(gl.code()), o.gltf_path + ": " + gl.error().message);
  Timings timings;
  timings.load_ms = ms_between(load_start, Clock::now());

  run_frames(**gl, *frame, o, timings);
  if (!o.out.empty()) {
    Image image = (*context)->read_pixels();
    if (Status s = write_png(o.out, image.surface()); !s) return fail(apps::exit_status_for(s.code()), s.message());
  }
  print_line(o, (*context)->renderer(), size, timings);
  return apps::exit_code(ExitStatus::success);
}

int run(int argc, char** argv) {
  CLI::App app{"Draws a glTF file through Mesa's OpenGL ES 2.0 as facet draws it: the peer picture and timing.",
               "facet-mesa-reference"};
  Options o;
  app.add_option("gltf", o.gltf_path, "glTF 2.0 file (.gltf or .glb)")->required();
  app.add_option("--out", o.out, "PNG file to write the last frame to");
  app.add_option("--size", o.size, "image size WIDTHxHEIGHT, each 1..8192")->capture_default_str();
  app.add_option("--frames", o.frames, "timed frames")->capture_default_str();
  app.add_option("--warmup", o.warmup, "untimed frames before them")->capture_default_str();
  app.add_option("--scene", o.scene, "glTF scene index (default: the file's default scene)");
  app.add_option("--camera", o.camera, "glTF camera index (cameras/N) to render from");
  app.add_option("--background", o.background, "clear colour RRGGBB or RRGGBBAA (hex)")->capture_default_str();
  app.add_flag("--linear", o.linear, "no sRGB decode of textures or encode of the output");
  app.footer(
      "Scene, camera and lights as facet-render chooses them (apps/common/gltf_view.h).\n"
      "The driver is Mesa's choice: GALLIUM_DRIVER=llvmpipe|softpipe, LP_NUM_THREADS=0\n"
      "for llvmpipe in the calling thread.\n"
      "Exit status: 0 success, 2 bad command line, 3 file that cannot be loaded or\n"
      "drawn, 4 output not writable, 5 no EGL/GLES2 driver.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int cli_status = app.exit(e);  // --help is a ParseError with exit code 0
    return cli_status == 0 ? apps::exit_code(ExitStatus::success) : apps::exit_code(ExitStatus::bad_command_line);
  }
  const std::optional<apps::Size> size = apps::parse_size(o.size);
  if (!size) return fail(ExitStatus::bad_command_line, "--size '" + o.size + "' is not WIDTHxHEIGHT with each in 1..8192");
  if (o.frames == 0) return fail(ExitStatus::bad_command_line, "--frames must be at least 1");
  const std::optional<Rgba8> background = apps::parse_hex_color(o.background);
  if (!background)
    return fail(ExitStatus::bad_command_line, "--background '" + o.background + "' is not RRGGBB or RRGGBBAA in hex");
  apps::GltfViewOptions view;
  view.scene = o.scene;
  view.camera = o.camera;
  view.background = *background;
  return reference(o, *size, view);
}

}  // namespace
}  // namespace facet::mesa_reference

int main(int argc, char** argv) { return facet::mesa_reference::run(argc, argv); }
