#include "apps/common/render_request.h"

#include <charconv>

#include "apps/common/color_option.h"
#include "apps/common/exit_status.h"
#include "apps/common/output_path.h"

namespace facet::apps {
namespace {

std::optional<std::uint32_t> parse_index(const std::string& text) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// The file's half of the checks.
Result<GltfViewOptions> check_gltf(const RenderCommand& c) {
  if (c.given.frame) return bad_option("--frame is for built-in scenes; a glTF file's animations take --time");
  GltfViewOptions view;
  if (!c.scene.empty()) {
    view.scene = parse_index(c.scene);
    if (!view.scene) return bad_option("--scene '" + c.scene + "': with a glTF file --scene is a scene index");
  }
  if (c.given.camera) view.camera = c.camera;
  const std::optional<Rgba8> background = parse_hex_color(c.background);
  if (!background) return bad_option("--background '" + c.background + "' is not RRGGBB or RRGGBBAA in hex");
  view.background = *background;
  const std::optional<ShadingOverride> shading = parse_shading(c.shading);
  if (!shading) return bad_option("--shading '" + c.shading + "' is not material, gouraud or phong");
  view.shading = *shading;
  return view;
}

// The built-in scene's half of the checks.
Result<const DemoScene*> check_demo(const RenderCommand& c) {
  if (c.given.camera || c.given.background) return bad_option("--camera and --background need a glTF file");
  if (c.given.shading) return bad_option("--shading needs a glTF file");
  if (c.given.time || c.given.animation)
    return bad_option("--time and --animation are for glTF files; a built-in scene takes --frame");
  if (c.scene.empty()) return bad_option("--scene or a glTF file is required (try --help)");
  const DemoScene* demo = find_demo_scene(c.scene);
  if (!demo) return bad_option("unknown scene '" + c.scene + "' (scenes: " + demo_scene_names() + ")");
  return demo;
}

// --sheet, and how many frames it holds unless --frames says.
Status check_sheet(const RenderCommand& c, RenderRequest& request) {
  request.sheet = parse_sheet_layout(c.sheet);
  if (!request.sheet) return bad_option("--sheet '" + c.sheet + "' is not COLSxROWS with each in 1..64");
  const std::uint32_t tiles = request.sheet->columns * request.sheet->rows;
  if (!c.given.frames) request.frames = tiles;
  if (request.frames > tiles)
    return bad_option("--frames " + std::to_string(request.frames) + " do not fit a " + c.sheet + " sheet");
  return {};
}

// --time, --animation, --frames, --fps and --sheet.
Status check_sequence(const RenderCommand& c, RenderRequest& request) {
  if (Status s = check_time_option(c.time); !s) return s;
  if (!(c.fps > 0.0 && c.fps <= 1000.0)) return bad_option("--fps must be above 0 and at most 1000");
  if (c.given.animation) request.animation = c.animation;
  request.frames = c.frames;
  if (!c.sheet.empty())
    if (Status s = check_sheet(c, request); !s) return s;
  if (request.frames < 1 || request.frames > 10000) return bad_option("--frames must be 1..10000");
  if (const double last = c.time + double(request.frames - 1) / c.fps; !(last <= max_sequence_seconds))
    return bad_option("--frames " + std::to_string(request.frames) + " at --fps " + std::to_string(c.fps) + " end at " +
                      std::to_string(last) + " s, past " + std::to_string(int(max_sequence_seconds)) + " s");
  if (request.sheet && c.out.empty()) return bad_option("--sheet is written to --out only; give --out");
  if (request.frames > 1 && !request.sheet && !c.out.empty()) {
    request.pattern = parse_frame_pattern(c.out);
    if (!request.pattern)
      return bad_option("--out '" + c.out + "': a sequence needs a file name with one %d or %0Nd (frame_%04d.png)");
  }
  if (c.stats && (request.frames > 1 || request.sheet))
    return bad_option("--stats times one frame; not with --frames or --sheet");
  request.animated = !c.gltf_path.empty() && (c.given.time || c.given.animation || request.frames > 1);
  return {};
}

// The touch scene draws through the frame loop: its frames follow its input,
// not --frame, and it is drawn whole, unturned, to files.
Status check_touch(const RenderCommand& c, const RenderRequest& request) {
  const bool input = !c.replay.empty() || !c.record.empty();
  if (!request.touch) {
    if (input) return bad_option("--replay and --record drive the touch scene: give --scene touch");
    return {};
  }
  if (c.given.frame) return bad_option("--frame: the touch scene's frames follow its input (--replay)");
  if (c.stats || request.sheet || c.display || request.rotation != Rotation::none)
    return bad_option(
        "the touch scene is drawn to files through the frame loop: not with --stats, --sheet, "
        "--display or --rotate");
  if (request.settings.visibility.mode != soft::Visibility::full)
    return bad_option("--visibility: the touch scene is drawn in full mode");
  if (!(c.fps >= 1.0 && c.fps <= 1000.0 && double(std::uint32_t(c.fps)) == c.fps))
    return bad_option("--fps: the touch scene's frame loop takes a whole number of frames a second, 1..1000");
  if (!c.replay.empty() && c.replay == c.record) return bad_option("--record would overwrite the --replay file");
  return {};
}

// The scene: the file's view options or the built-in scene.
Status check_scene(const RenderCommand& c, RenderRequest& request) {
  if (c.gltf_path.empty() && c.scene == touch_scene_name) {
    if (c.given.camera || c.given.background || c.given.shading || c.given.time || c.given.animation)
      return bad_option("--camera, --background, --shading, --time and --animation need a glTF file");
    request.touch = true;
    return {};
  }
  if (c.gltf_path.empty()) {
    Result<const DemoScene*> demo = check_demo(c);
    if (!demo) return demo.status();
    request.demo = *demo;
    return {};
  }
  Result<GltfViewOptions> view = check_gltf(c);
  if (!view) return view.status();
  request.view = *view;
  return {};
}

}  // namespace

Result<RenderRequest> check_render_command(const RenderCommand& c) {
  if (c.out.empty() && !c.display) return bad_option("--out or --display is required (try --help)");
  RenderRequest request;
  if (Status s = check_scene(c, request); !s) return s.error();
  request.load = gltf_load_options(c.budget);
  Result<RenderSettings> settings = check_render_options(c.render);
  if (!settings) return settings.error();
  request.settings = *settings;
  request.view.anti_aliasing = settings->anti_aliasing;
  const std::optional<Rotation> rotation = parse_rotation(c.rotate);
  if (!rotation) return bad_option("--rotate '" + c.rotate + "' is not 0, 90, 180 or 270");
  request.rotation = *rotation;
  if (Status s = check_sequence(c, request); !s) return s.error();
  if (Status s = check_touch(c, request); !s) return s.error();
  if (Status s = request.pattern || c.out.empty() ? Status{} : check_output_path(c.out); !s)
    return make_error(s.code(), "--out " + s.message());
  return request;
}

}  // namespace facet::apps
