# Sources of runtime/assets (procedural meshes).
target_sources(facet_runtime PRIVATE primitives.cpp)
