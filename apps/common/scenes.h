// The loaders of the built-in scenes, one per scene_*.cpp, listed by the registry
// (demo_registry.cpp); and the pattern they share.
#pragma once

#include <memory>
#include <utility>

#include "apps/common/demo_scene.h"

namespace facet::apps {

Result<std::unique_ptr<DemoInstance>> load_cube_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_icosphere_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_triangles_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_sphere10k_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_fixture_f_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_procedural_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_overdraw_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_handheld_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_tentacle_scene(Backend& backend);
// scene_particles.cpp: the presets side by side, and each alone.
Result<std::unique_ptr<DemoInstance>> load_particles_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_fireworks_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_flame_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_fountain_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_smoke_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_snow_scene(Backend& backend);
Result<std::unique_ptr<DemoInstance>> load_sparks_scene(Backend& backend);

// Constructs Scene(backend) and runs its create(), which makes its resources.
template <class Scene>
Result<std::unique_ptr<DemoInstance>> load_scene(Backend& backend) {
  auto scene = std::make_unique<Scene>(backend);
  if (Status status = scene->create(); !status) return status.error();
  return std::unique_ptr<DemoInstance>(std::move(scene));
}

}  // namespace facet::apps
