// facet-render: renders one frame of a glTF 2.0 file, or of a built-in demo scene,
// to a PNG file.
//
//   facet-render SCENE.gltf|SCENE.glb --out FILE.png [--size WxH] [--camera N] [--scene N]
//                [--background RRGGBB[AA]] [--shading material|gouraud|phong] [--format NAME]
//                [--backend soft] [--dither]
//   facet-render --scene NAME --out FILE.png [--size WxH] [--format NAME] [--frame N]
//                [--backend soft] [--dither]
//
// With a file, --scene is a glTF scene index (default: the file's default scene),
// --camera a glTF camera index, and the scene, camera and lights follow
// apps/common/gltf_view.h: camera N at the first node carrying it (depth first),
// else the scene's first camera node, else a camera framing everything the scene
// draws from the front (+Z), 30 degrees to the right and 20 up; its
// KHR_lights_punctual lights, or a headlight (ambient plus a light from the
// camera's upper left) when it has none. The
// background (default opaque black) is written unchanged in the output's encoding.
// The loader's warnings go to stderr as "facet-render: warning: ...". --frame and
// --scene NAME are for built-in scenes, --camera, --background and --shading for
// files. --shading gouraud or phong lights every lit, non-flat material per vertex
// or per pixel (FrameDesc::shading_override); material (the default) keeps each
// material's own.
//
// Exit statuses are those of every facet-* tool (apps/common/exit_status.h): 2 for a
// bad command line (a malformed --background included), 3 for a file that cannot be
// loaded and for a --camera or --scene the file does not have; each failure names
// its cause on stderr.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "apps/common/color_option.h"
#include "apps/common/demo_scene.h"
#include "apps/common/exit_status.h"
#include "apps/common/gltf_view.h"
#include "apps/common/tool_options.h"
#include "backends/display/png/png_io.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/render/image.h"

namespace facet::apps {
namespace {

struct Options {
  std::string gltf_path;
  std::string scene;
  std::string out;
  std::string size = "320x240";
  std::string format = "XRGB8888";
  std::uint32_t frame = 0;
  std::uint32_t camera = 0;
  std::string background = "000000";
  std::string shading = "material";
  std::string backend = "soft";
  bool dither = false;
  // Which of the options that depend on the kind of scene were given.
  CLI::Option* frame_option = nullptr;
  CLI::Option* camera_option = nullptr;
  CLI::Option* background_option = nullptr;
  CLI::Option* shading_option = nullptr;
};

// What the command line asks for, once every value is checked.
struct Request {
  const DemoScene* demo = nullptr;  // nullptr: the glTF file
  GltfViewOptions view;
  Size size;
  PixelFormat format = PixelFormat::xrgb8888;
};

int fail(ExitStatus status, const std::string& message) {
  std::fprintf(stderr, "facet-render: %s\n", message.c_str());
  return exit_code(status);
}

void warn(const std::string& message) { std::fprintf(stderr, "facet-render: warning: %s\n", message.c_str()); }

std::string help_footer() {
  std::string text = "Scenes (--scene NAME, without a file):\n";
  for (const DemoScene& scene : demo_scenes()) text += "  " + std::string(scene.name) + ": " + scene.summary + "\n";
  text += "\nFormats: " + render_format_names() + "\n";
  text +=
      "\nglTF files: --scene N picks scene N (default: the file's default scene). Camera:\n"
      "--camera N at the first node carrying it (depth first), else the scene's first\n"
      "camera node, else a 45-degree camera framing the whole scene from the front\n"
      "(+Z), 30 degrees to the right and 20 up. A perspective camera keeps its\n"
      "aspectRatio (else the image's). Lights: the scene's directional, point and spot\n"
      "lights (intensity clamped to 1); a scene without lights gets a headlight\n"
      "(ambient 0.25 and 0.8 from the camera's upper left). --background is written\n"
      "unchanged.\n";
  text +=
      "\nExit status: 0 success, 2 bad command line, 3 input that cannot be rendered\n"
      "(also a --camera or --scene the file lacks), 4 output not writable, 5 backend\n"
      "unavailable.\n";
  return text;
}

void add_options(CLI::App& app, Options& o) {
  app.add_option("gltf", o.gltf_path, "glTF 2.0 file to render (.gltf or .glb)");
  app.add_option("--scene", o.scene, "with a file: glTF scene index; without: built-in scene (listed below)");
  app.add_option("--out", o.out, "PNG file to write; required");
  app.add_option("--size", o.size, "image size WIDTHxHEIGHT, each 1..8192")->capture_default_str();
  app.add_option("--format", o.format, "pixel format to render in (listed below)")->capture_default_str();
  o.frame_option = app.add_option("--frame", o.frame, "frame number of a built-in scene's animation");
  o.camera_option = app.add_option("--camera", o.camera, "glTF camera index (cameras/N) to render from");
  o.background_option =
      app.add_option("--background", o.background, "clear colour RRGGBB or RRGGBBAA (hex), glTF only");
  o.shading_option = app.add_option("--shading", o.shading,
                                    "material, gouraud or phong: per-vertex or per-pixel lighting for every "
                                    "lit material, glTF only")
                         ->capture_default_str();
  app.add_option("--backend", o.backend, "renderer: soft (gles2 comes later)")->capture_default_str();
  app.add_flag("--dither", o.dither, "ordered dither when rendering to a 565 format");
  app.footer(help_footer());
}

std::optional<std::uint32_t> parse_index(const std::string& text) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// The file's half of the checks; an empty optional has already reported why.
std::optional<GltfViewOptions> check_gltf(const Options& o, int& status) {
  auto refuse = [&status](const std::string& message) {
    status = fail(ExitStatus::bad_command_line, message);
    return std::nullopt;
  };
  if (o.frame_option->count()) return refuse("--frame is for built-in scenes; a glTF file has no animation yet");
  GltfViewOptions view;
  if (!o.scene.empty()) {
    view.scene = parse_index(o.scene);
    if (!view.scene) return refuse("--scene '" + o.scene + "': with a glTF file --scene is a scene index");
  }
  if (o.camera_option->count()) view.camera = o.camera;
  const std::optional<Rgba8> background = parse_hex_color(o.background);
  if (!background) return refuse("--background '" + o.background + "' is not RRGGBB or RRGGBBAA in hex");
  view.background = *background;
  const std::optional<ShadingOverride> shading = parse_shading(o.shading);
  if (!shading) return refuse("--shading '" + o.shading + "' is not material, gouraud or phong");
  view.shading = *shading;
  return view;
}

// The built-in scene's half of the checks.
const DemoScene* check_demo(const Options& o, int& status) {
  auto refuse = [&status](const std::string& message) {
    status = fail(ExitStatus::bad_command_line, message);
    return nullptr;
  };
  if (o.camera_option->count() || o.background_option->count())
    return refuse("--camera and --background need a glTF file");
  if (o.shading_option->count()) return refuse("--shading needs a glTF file");
  if (o.scene.empty()) return refuse("--scene or a glTF file is required (try --help)");
  const DemoScene* demo = find_demo_scene(o.scene);
  if (!demo) return refuse("unknown scene '" + o.scene + "' (scenes: " + demo_scene_names() + ")");
  return demo;
}

// The checks CLI11 does not do; an empty optional has already reported why.
std::optional<Request> check(const Options& o, int& status) {
  auto refuse = [&status](const std::string& message) {
    status = fail(ExitStatus::bad_command_line, message);
    return std::nullopt;
  };
  if (o.out.empty()) return refuse("--out is required (try --help)");
  Request request;
  if (o.gltf_path.empty()) {
    request.demo = check_demo(o, status);
    if (!request.demo) return std::nullopt;
  } else {
    std::optional<GltfViewOptions> view = check_gltf(o, status);
    if (!view) return std::nullopt;
    request.view = *view;
  }
  const std::optional<Size> size = parse_size(o.size);
  if (!size) return refuse("--size '" + o.size + "' is not WIDTHxHEIGHT with each in 1..8192");
  request.size = *size;
  const std::optional<PixelFormat> format = parse_render_format(o.format);
  if (!format) return refuse("unknown --format '" + o.format + "' (formats: " + render_format_names() + ")");
  request.format = *format;
  return request;
}

// One frame of the built-in scene into `target`.
Status render_demo(const Options& o, const Request& request, Backend& backend, const RenderTarget& target) {
  Result<std::unique_ptr<DemoInstance>> scene = request.demo->load(backend);
  if (!scene) return make_error(scene.code(), "scene '" + o.scene + "': " + scene.error().message);
  if (Status s = (*scene)->render(target, o.frame); !s)
    return make_error(s.code(), "scene '" + o.scene + "': " + s.message());
  return {};
}

// The file loaded, its warnings printed, and one frame of it into `target`.
Status render_gltf(const Options& o, const Request& request, Backend& backend, const RenderTarget& target) {
  Result<LoadedScene> loaded = load_gltf(o.gltf_path);
  if (!loaded) return loaded.status();
  for (const std::string& warning : loaded->warnings) warn(warning);
  GltfView view(backend);
  const float aspect = static_cast<float>(request.size.width) / static_cast<float>(request.size.height);
  if (Status s = view.prepare(loaded->scene, request.view, aspect); !s)
    return make_error(s.code(), o.gltf_path + ": " + s.message());
  if (view.lighting().ignored > 0)
    warn(o.gltf_path + ": " + std::to_string(view.lighting().ignored) +
         " light(s) not drawn: degenerate, or past the " + std::to_string(max_lights) + " a frame takes");
  if (Status s = view.render(target); !s) return make_error(s.code(), o.gltf_path + ": " + s.message());
  return {};
}

int render(const Options& o, const Request& request) {
  Result<std::unique_ptr<Backend>> backend = create_backend(o.backend);
  if (!backend) {
    const ExitStatus status = backend.code() == ErrorCode::invalid_argument ? ExitStatus::bad_command_line
                                                                            : ExitStatus::backend_unavailable;
    return fail(status, backend.error().message);
  }
  Result<Image> image = Image::create(request.size.width, request.size.height, request.format);
  if (!image) return fail(ExitStatus::unrenderable_input, image.error().message);
  RenderTarget target;
  target.color = image->surface();
  target.dither = o.dither;
  const Status rendered = request.demo ? render_demo(o, request, **backend, target)
                                       : render_gltf(o, request, **backend, target);
  if (!rendered) return fail(exit_status_for(rendered.code()), rendered.message());
  if (Status s = write_png(o.out, image->surface()); !s) return fail(exit_status_for(s.code()), s.message());
  return exit_code(ExitStatus::success);
}

int run(int argc, char** argv) {
  CLI::App app{"Renders one frame of a glTF 2.0 file or a built-in facet scene to a PNG file.", "facet-render"};
  Options options;
  add_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError with exit code 0; every real parse error is a bad command line.
    const int cli_status = app.exit(e);
    return cli_status == 0 ? exit_code(ExitStatus::success) : exit_code(ExitStatus::bad_command_line);
  }
  int status = 0;
  const std::optional<Request> request = check(options, status);
  if (!request) return status;
  return render(options, *request);
}

}  // namespace
}  // namespace facet::apps

int main(int argc, char** argv) { return facet::apps::run(argc, argv); }
