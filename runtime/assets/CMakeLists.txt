# Sources of runtime/assets (procedural meshes).
target_sources(facet_runtime PRIVATE primitives.cpp)
if(FACET_WITH_GLTF)
  add_subdirectory(gltf)
endif()
