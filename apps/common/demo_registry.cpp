#include <algorithm>
#include <array>

#include "apps/common/demo_scene.h"
#include "apps/common/scenes.h"

namespace facet::apps {
namespace {

constexpr std::array<DemoScene, 16> scenes = {{
    {"cube", "a rotating cube, one colour per face, lit per vertex (Gouraud)", load_cube_scene},
    {"icosphere", "three rotating 320-triangle icospheres, lit flat, Gouraud and Phong (left to right)",
     load_icosphere_scene},
    {"triangles", "200 seeded random triangles with vertex colours, overlapping in depth, unlit", load_triangles_scene},
    {"sphere10k", "the SPHERE10K benchmark: a 10000-triangle sphere, Gouraud, no culling, one turn in 100 frames",
     load_sphere10k_scene},
    {"fixture_f", "a red 'F' on a blue quad, unlit and still: shows flips and swapped channels", load_fixture_f_scene},
    {"procedural", "a rotating cube with a marble texture made of Perlin noise at load time, lit per vertex",
     load_procedural_scene},
    {"overdraw", "eight large lit spheres in a row, drawn farthest first: each pixel drawn over several times",
     load_overdraw_scene},
    {"handheld",
     "a 320x240 handheld screen: a textured cube and an orb over a flat-shaded tiled floor, two lights, a "
     "translucent status bar; RGB565 textures",
     load_handheld_scene},
    {"tentacle",
     "a skinned tube swaying on a chain of 12 joints and breathing through a morph target, keyframed from "
     "code; --frame N is N / 30 s",
     load_tentacle_scene},
    {"particles",
     "the particle presets over a ground plane: flame, fountain, smoke and sparks carried round a circle, "
     "fireworks behind, snow over all; --frame N is 4.6 + N / 30 s",
     load_particles_scene},
    {"particles_fireworks", "the fireworks preset: an additive burst every 3.5 s; --frame N is 0.8 + N / 30 s",
     load_fireworks_scene},
    {"particles_flame", "the flame preset on a pedestal, additive; --frame N is 2 + N / 30 s", load_flame_scene},
    {"particles_fountain", "the fountain preset, alpha-blended drops bouncing on the ground; --frame N is 2 + N / 30 s",
     load_fountain_scene},
    {"particles_smoke", "the smoke preset, alpha-blended puffs drifting in the wind; --frame N is 4 + N / 30 s",
     load_smoke_scene},
    {"particles_snow", "the snow preset, alpha-blended flakes falling over the ground; --frame N is 5 + N / 30 s",
     load_snow_scene},
    {"particles_sparks",
     "the sparks preset, additive and stretched, thrown from an emitter carried round a circle; --frame N is "
     "2 + N / 30 s",
     load_sparks_scene},
}};

}  // namespace

std::span<const DemoScene> demo_scenes() { return scenes; }

const DemoScene* find_demo_scene(std::string_view name) {
  const auto it = std::find_if(scenes.begin(), scenes.end(), [name](const DemoScene& s) { return s.name == name; });
  return it == scenes.end() ? nullptr : &*it;
}

std::string demo_scene_names(std::string_view separator) {
  std::string names;
  for (const DemoScene& scene : scenes) {
    if (!names.empty()) names += separator;
    names += scene.name;
  }
  return names;
}

}  // namespace facet::apps
