# Sources of runtime/assets (procedural meshes and, in procedural/, textures).
target_sources(facet_runtime PRIVATE primitives.cpp validate_scene.cpp)
add_subdirectory(procedural)
if(FACET_WITH_GLTF)
  add_subdirectory(gltf)
endif()
