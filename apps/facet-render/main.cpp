// facet-render: renders one frame of a glTF 2.0 file, or of a built-in demo
// scene, to a PNG file; or a sequence of frames, or a contact sheet of them.
//
//   facet-render SCENE.gltf|SCENE.glb --out FILE.png [options]
//   facet-render --scene NAME --out FILE.png [options]
//
// docs/TOOLS.md describes every option, the --stats line, the device
// configuration it reads (--config, --print-config; apps/common/tool_config.h)
// and the exit statuses (apps/common/exit_status.h). This file is the command line; the checks are
// render_request.h's and render_options.h's, the rendering render_run.h's.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "apps/common/config_cli.h"
#include "apps/common/demo_scene.h"
#include "apps/common/display_flag.h"
#include "apps/common/exit_status.h"
#include "apps/common/frame_sequence.h"
#include "apps/common/render_request.h"
#include "apps/common/render_run.h"
#include "apps/common/tool_cli.h"
#include "apps/common/tool_config.h"
#include "apps/common/tool_main.h"
#include "apps/common/tool_options.h"

namespace facet::apps {
namespace {

std::string help_footer() {
  std::string text = "Scenes (--scene NAME, without a file):\n";
  for (const DemoScene& scene : demo_scenes()) text += "  " + std::string(scene.name) + ": " + scene.summary + "\n";
  text += "  " + std::string(touch_scene_name) +
          ": a cube and fireworks sparks driven by input through the frame loop (--replay, --record): drags turn\n"
          "    the cube, a swipe spins it, a pinch scales it, a tap throws sparks, a double tap resets it\n";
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
      "unavailable (gles2: not in this build, or no EGL/OpenGL ES 2.0 on this machine;\n"
      "--display drm: no DRM display opens); a display lost mid-run is 3.\n";
  return text;
}

// The tool's options; `keys` notes which flags that are configuration keys were given.
void add_options(CLI::App& app, RenderCommand& c, ConfigKeyFlags& keys) {
  RenderCommand::Given& given = c.given;
  app.add_option("gltf", c.gltf_path, "glTF 2.0 file to render (.gltf or .glb)");
  app.add_option("--scene", c.scene, "with a file: glTF scene index; without: built-in scene (listed below)");
  app.add_option("--out", c.out, "PNG file to write; required unless --display is given");
  add_render_options(app, c.render, keys);
  note_given(app.add_option("--frame", c.frame, "frame number of a built-in scene's animation"), given.frame);
  note_given(app.add_option("--camera", c.camera, "glTF camera index (cameras/N) to render from"), given.camera);
  note_given(app.add_option("--background", c.background, "clear colour RRGGBB or RRGGBBAA (hex), glTF only"),
             given.background);
  note_given(
      app.add_option("--shading", c.shading,
                     "material, gouraud or phong: per-vertex or per-pixel lighting for every lit material, glTF only")
          ->capture_default_str(),
      given.shading);
  app.add_flag("--dither", c.dither, "ordered dither when rendering to a 565 format");
  note_given(app.add_option("--rotate", c.rotate, "turn the output clockwise: 0, 90, 180 or 270; display.rotation")
                 ->capture_default_str(),
             keys.rotate);
  app.add_flag("--stats", c.stats, "render 10 more frames and print memory and time per frame");
  note_given(
      app.add_option("--time", c.time,
                     "glTF: seconds at which every animation is sampled; it and a sequence's last frame within +-" +
                         std::to_string(int(max_sequence_seconds))),
      given.time);
  note_given(app.add_option("--animation", c.animation, "glTF: sample only animation N"), given.animation);
  note_given(app.add_option("--frames", c.frames, "frames to render, 1..10000, into --out's %04d pattern"),
             given.frames);
  app.add_option("--fps", c.fps, "frames a second of a sequence")->capture_default_str();
  app.add_option("--sheet", c.sheet, "write the frames as one COLSxROWS contact sheet at --out");
  app.add_option("--replay", c.replay,
                 "--scene touch: an input record (docs/INPUT.md) fed at its ticks on the fake clock");
  app.add_option("--record", c.record, "--scene touch: write the input the frames consumed to this record file");
  add_texture_budget_options(app, c.budget);
  app.footer(help_footer());
}

int run(int argc, char** argv) {
  CLI::App app{"Renders one frame of a glTF 2.0 file or a built-in facet scene to a PNG file.", "facet-render"};
  RenderCommand command;
  ConfigKeyFlags keys;
  add_options(app, command, keys);
  ConfigOptions config;
  // --camera N is the glTF camera here; --display takes the headless keys too (display_flag.h).
  constexpr std::string_view own_flags[] = {"camera", "display"};
  add_config_options(app, config, own_flags);
  DisplayFlag display_flag;
  add_display_flag(app, display_flag);
  if (const std::optional<int> status = parse_command_line(app, argc, argv)) return *status;
  if (Status s = apply_display_flag(display_flag, config); !s) {
    std::fprintf(stderr, "facet-render: %s\n", s.message().c_str());
    return exit_code(ExitStatus::bad_command_line);
  }
  config::DisplayConfig display_config;
  if (const std::optional<int> status =
          configure_tool("facet-render", config, keys, command.render, &command.rotate, &display_config))
    return *status;
  std::optional<ToolDisplay> display = tool_display_from(display_flag, display_config);
  if (display) {
    display->size_given = app.count("--size") > 0;
    display->format_given = app.count("--format") > 0;
  }
  command.display = display.has_value();
  const Result<RenderRequest> request = check_render_command(command);
  if (!request) {
    std::fprintf(stderr, "facet-render: %s\n", request.error().message.c_str());
    return exit_code(exit_status_for(request.code(), ToolStep::command_line));
  }
  return run_render(command, *request, display ? &*display : nullptr);
}

}  // namespace
}  // namespace facet::apps

int main(int argc, char** argv) { return facet::apps::run_guarded("facet-render", facet::apps::run, argc, argv); }
