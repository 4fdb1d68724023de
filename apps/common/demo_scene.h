// The built-in demo scenes of facet-render, facet-bench, the examples and the
// golden tests: small procedural scenes that need no file. A scene is loaded onto
// one backend (its meshes and materials are created there) and then draws any
// frame number: animation is a function of the frame, with a fixed step, so frame
// f looks the same on every run, every CPU and every backend.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "runtime/backend/backend.h"
#include "runtime/core/error.h"

namespace facet::apps {

// A scene loaded onto a backend. It owns its backend resources and releases them
// when destroyed, so it must not outlive the backend.
class DemoInstance {
 public:
  virtual ~DemoInstance() = default;
  // One whole frame into target: begin_frame, the draws, end_frame. Allocates
  // nothing; fails only where the backend's begin_frame or end_frame fails.
  virtual Status render(const RenderTarget& target, std::uint32_t frame) = 0;
  // The bytes its particle systems hold (runtime/particles/: the pools and the
  // front end's geometry buffers), fixed at load; 0 for a scene without any.
  virtual std::size_t particle_bytes() const { return 0; }

  AntiAliasing anti_aliasing = AntiAliasing::none;  // of every frame render() draws
};

struct DemoScene {
  const char* name;
  const char* summary;  // one line for --help
  Result<std::unique_ptr<DemoInstance>> (*load)(Backend& backend);
};

// Every built-in scene, in the order --help lists them.
std::span<const DemoScene> demo_scenes();
// nullptr for a name that is not a built-in scene.
const DemoScene* find_demo_scene(std::string_view name);
// "cube, icosphere, ..." for messages and help text.
std::string demo_scene_names(std::string_view separator = ", ");

}  // namespace facet::apps
