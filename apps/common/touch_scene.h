// The "touch" scene of facet-render: a scene its input drives, drawn through
// the frame loop (touch_run.h). A cube over a ground plane turns with drags
// (x turns it about the vertical, y tips it) and a swipe gives it a spin that
// slows down; a pinch scales it; a tap throws a burst of fireworks sparks
// from the point tapped (on the plane through the origin facing the camera);
// a double tap puts the cube back. Its time is the loop's ticks, its input the
// loop's FrameInput, so the same input at the same ticks draws the same frames.
#pragma once

#include <cstdint>
#include <memory>

#include "runtime/backend/backend.h"
#include "runtime/core/error.h"
#include "runtime/loop/input_stage.h"
#include "runtime/scene/animation_clip.h"

namespace facet::apps {

class TouchScene {
 public:
  virtual ~TouchScene() = default;
  // The frame's events and gestures; the logical size maps touches to the scene.
  virtual void input(const loop::FrameInput& input, std::int32_t width, std::int32_t height) = 0;
  virtual void update(Ticks step) = 0;
  virtual Status render(const RenderTarget& target) = 0;
};

// The scene, its meshes and particle system made on `backend`, which it must not outlive.
Result<std::unique_ptr<TouchScene>> load_touch_scene(Backend& backend);

}  // namespace facet::apps
