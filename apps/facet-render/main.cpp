// facet-render: renders one frame of a built-in demo scene to a PNG file.
//
//   facet-render --scene NAME --out FILE.png [--size WxH] [--format NAME]
//                [--frame N] [--backend soft] [--dither]
//
// A positional argument is reserved for glTF files, which come later; today it is
// refused with exit status 3. Exit statuses are those of every facet-* tool
// (apps/common/exit_status.h); each failure names its cause on stderr.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "apps/common/demo_scene.h"
#include "apps/common/exit_status.h"
#include "apps/common/tool_options.h"
#include "backends/display/png/png_io.h"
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
  std::string backend = "soft";
  bool dither = false;
};

// What the command line asks for, once every value is checked.
struct Request {
  const DemoScene* scene = nullptr;
  Size size;
  PixelFormat format = PixelFormat::xrgb8888;
};

int fail(ExitStatus status, const std::string& message) {
  std::fprintf(stderr, "facet-render: %s\n", message.c_str());
  return exit_code(status);
}

std::string help_footer() {
  std::string text = "Scenes:\n";
  for (const DemoScene& scene : demo_scenes()) text += "  " + std::string(scene.name) + ": " + scene.summary + "\n";
  text += "\nFormats: " + render_format_names() + "\n";
  text +=
      "\nExit status: 0 success, 2 bad command line, 3 input that cannot be rendered,\n"
      "4 output not writable, 5 backend unavailable.\n";
  return text;
}

void add_options(CLI::App& app, Options& o) {
  app.add_option("gltf", o.gltf_path, "glTF file to render (reserved: not supported yet)");
  app.add_option("--scene", o.scene, "built-in scene to render (listed below); required");
  app.add_option("--out", o.out, "PNG file to write; required");
  app.add_option("--size", o.size, "image size WIDTHxHEIGHT, each 1..8192")->capture_default_str();
  app.add_option("--format", o.format, "pixel format to render in (listed below)")->capture_default_str();
  app.add_option("--frame", o.frame, "frame number of the scene's animation")->capture_default_str();
  app.add_option("--backend", o.backend, "renderer: soft (gles2 comes later)")->capture_default_str();
  app.add_flag("--dither", o.dither, "ordered dither when rendering to a 565 format");
  app.footer(help_footer());
}

// The checks CLI11 does not do; an empty optional has already reported why.
std::optional<Request> check(const Options& o, int& status) {
  auto refuse = [&status](ExitStatus s, const std::string& message) {
    status = fail(s, message);
    return std::nullopt;
  };
  if (!o.gltf_path.empty())
    return refuse(ExitStatus::unrenderable_input, "'" + o.gltf_path + "': glTF input is not supported yet");
  if (o.scene.empty()) return refuse(ExitStatus::bad_command_line, "--scene is required (try --help)");
  if (o.out.empty()) return refuse(ExitStatus::bad_command_line, "--out is required (try --help)");
  Request request;
  request.scene = find_demo_scene(o.scene);
  if (!request.scene)
    return refuse(ExitStatus::bad_command_line, "unknown scene '" + o.scene + "' (scenes: " + demo_scene_names() + ")");
  const std::optional<Size> size = parse_size(o.size);
  if (!size)
    return refuse(ExitStatus::bad_command_line, "--size '" + o.size + "' is not WIDTHxHEIGHT with each in 1..8192");
  request.size = *size;
  const std::optional<PixelFormat> format = parse_render_format(o.format);
  if (!format)
    return refuse(ExitStatus::bad_command_line,
                  "unknown --format '" + o.format + "' (formats: " + render_format_names() + ")");
  request.format = *format;
  return request;
}

int render(const Options& o, const Request& request) {
  Result<std::unique_ptr<Backend>> backend = create_backend(o.backend);
  if (!backend) {
    const ExitStatus status = backend.code() == ErrorCode::invalid_argument ? ExitStatus::bad_command_line
                                                                            : ExitStatus::backend_unavailable;
    return fail(status, backend.error().message);
  }
  Result<std::unique_ptr<DemoInstance>> scene = request.scene->load(**backend);
  if (!scene) return fail(ExitStatus::unrenderable_input, "scene '" + o.scene + "': " + scene.error().message);
  Result<Image> image = Image::create(request.size.width, request.size.height, request.format);
  if (!image) return fail(ExitStatus::unrenderable_input, image.error().message);

  RenderTarget target;
  target.color = image->surface();
  target.dither = o.dither;
  if (Status s = (*scene)->render(target, o.frame); !s)
    return fail(exit_status_for(s.code()), "scene '" + o.scene + "': " + s.message());
  if (Status s = write_png(o.out, image->surface()); !s) return fail(exit_status_for(s.code()), s.message());
  return exit_code(ExitStatus::success);
}

int run(int argc, char** argv) {
  CLI::App app{"Renders one frame of a built-in facet scene to a PNG file.", "facet-render"};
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
