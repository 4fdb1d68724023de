// facet-render's command as given (what to render, where, and how: a glTF file
// or a built-in scene, the output options, a sequence of frames), and the check
// that turns it into a RenderRequest or refuses it naming the flag. The check
// reads no file: the scene is loaded when it is rendered (render_run.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "apps/common/demo_scene.h"
#include "apps/common/frame_sequence.h"
#include "apps/common/gltf_view.h"
#include "apps/common/render_options.h"
#include "apps/common/texture_budget.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/rotation.h"
#include "runtime/core/error.h"

namespace facet::apps {

struct RenderCommand {
  std::string gltf_path;  // empty: a built-in scene
  std::string scene;      // with a file: a glTF scene index; without: a built-in scene's name
  std::string out;        // empty: frames go to the display only
  bool display = false;   // a display is drawn to (--display, or the configuration's display.driver)
  RenderOptions render;
  TextureBudgetOptions budget;
  bool dither = false;
  std::string rotate = "0";
  bool stats = false;
  // A built-in scene's.
  std::uint32_t frame = 0;
  // A file's.
  std::uint32_t camera = 0;
  std::string background = "000000";
  std::string shading = "material";
  double time = 0.0;
  std::uint32_t animation = 0;
  // Sequences.
  std::uint32_t frames = 1;
  double fps = 30.0;
  std::string sheet;
  // The touch scene's input (touch_run.h): an input record to replay, and one to write.
  std::string replay;
  std::string record;
  // Which of the options that belong to one kind of scene were given.
  struct Given {
    bool frame = false, camera = false, background = false, shading = false;
    bool time = false, animation = false, frames = false;
  } given;
};

// What the command asks for, once every value is checked.
// The scene --scene touch names: drawn through the frame loop, driven by input.
inline constexpr const char* touch_scene_name = "touch";

struct RenderRequest {
  const DemoScene* demo = nullptr;  // nullptr: the glTF file, or the touch scene
  bool touch = false;               // the touch scene (touch_scene.h), through the frame loop
  GltfViewOptions view;
  GltfLoadOptions load;  // the tools' texture budget (texture_budget.h) or the command's
  RenderSettings settings;
  Rotation rotation = Rotation::none;
  // Animation and sequences.
  bool animated = false;  // a file posed at frame times (--time, --animation or --frames)
  std::optional<std::uint32_t> animation;
  std::uint32_t frames = 1;
  std::optional<FramePattern> pattern;  // --frames > 1 without --sheet
  std::optional<SheetLayout> sheet;
};

// The request, or the first thing wrong: invalid_argument for a bad or
// misplaced option (exit 2), file_unwritable for an --out that cannot be
// written (exit 4; exit_status_for at ToolStep::command_line).
Result<RenderRequest> check_render_command(const RenderCommand& command);

}  // namespace facet::apps
