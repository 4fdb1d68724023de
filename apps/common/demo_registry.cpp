#include <algorithm>
#include <array>

#include "apps/common/demo_scene.h"
#include "apps/common/scenes.h"

namespace facet::apps {
namespace {

constexpr std::array<DemoScene, 9> scenes = {{
    {"cube", "a rotating cube, one colour per face, lit per vertex (Gouraud)", load_cube_scene},
    {"icosphere", "three rotating 320-triangle icospheres, lit flat, Gouraud and Phong (left to right)", load_icosphere_scene},
    {"triangles", "200 seeded random triangles with vertex colours, overlapping in depth, unlit",
     load_triangles_scene},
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
