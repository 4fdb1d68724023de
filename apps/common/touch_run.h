// facet-render's touch scene (touch_scene.h) through the frame loop: the
// headless display on the fake clock in game mode at the frame rate asked,
// the input stage with a replay feeding it (--replay) and a recorder writing
// what it consumed (--record), each frame handed on as it is drawn. On the
// fake clock the same replay draws the same bytes every run, and a recording
// replays to the frames it was made with.
#pragma once

#include <cstdint>
#include <string>

#include "runtime/backend/backend.h"
#include "runtime/core/error.h"

namespace facet::apps {

struct TouchRunDesc {
  std::int32_t width = 320, height = 240;
  PixelFormat format = PixelFormat::xrgb8888;
  std::uint32_t frames = 1;
  std::uint32_t fps = 30;      // the simulated refresh, and a fixed step a frame
  std::string replay_path;     // empty: no input
  std::string record_path;     // empty: nothing recorded
  Backend* backend = nullptr;  // required: the scene is drawn with it
  // Each frame, once drawn: the logical image and its index from 0. A failure ends the run.
  Status (*frame_done)(const ColorSurface& image, std::uint32_t frame, void* user) = nullptr;
  void* user = nullptr;
};

// The frames; an error names the file (a replay that does not parse gives
// its FILE:LINE) or the step that failed.
Status run_touch_frames(const TouchRunDesc& desc);

}  // namespace facet::apps
