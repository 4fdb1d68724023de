# Sources of runtime/scene (the scene model: data, hierarchy, bounds, cameras,
# queries, checks). scene.h is header-only.
target_sources(facet_runtime PRIVATE bounds.cpp camera.cpp hierarchy.cpp index_narrowing.cpp mesh_data.cpp scene_query.cpp
  image_release.cpp)
