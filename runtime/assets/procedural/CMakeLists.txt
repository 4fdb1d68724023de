# Sources of runtime/assets/procedural (procedural textures on facet::math's
# Perlin noise): integer only and platform-free, part of facet_assets.
target_sources(facet_assets PRIVATE procedural_texture.cpp)
