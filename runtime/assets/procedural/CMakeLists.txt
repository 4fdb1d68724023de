# Sources of runtime/assets/procedural (Perlin noise and procedural textures):
# integer only and platform-free, part of facet_runtime.
target_sources(facet_runtime PRIVATE procedural_texture.cpp)
