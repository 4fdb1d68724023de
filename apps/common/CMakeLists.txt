# facet_demo: the built-in demo scenes and what every facet-* tool shares (exit
# statuses, option parsing, backend creation, drawing a loaded glTF scene). Used by
# the apps, tests and bench.
add_library(facet_demo STATIC
  color_option.cpp
  demo_registry.cpp
  gltf_view.cpp
  scene_cube.cpp
  scene_fixture_f.cpp
  scene_icosphere.cpp
  scene_overdraw.cpp
  scene_procedural.cpp
  scene_resources.cpp
  scene_sphere10k.cpp
  scene_triangles.cpp
  tool_options.cpp)
facet_target_options(facet_demo)
target_link_libraries(facet_demo PUBLIC facet::runtime facet::soft)
