# Perlin noise and the procedural textures built on it (runtime/assets/procedural).
facet_add_test(procedural_tests SOURCES noise_test.cpp procedural_texture_test.cpp LIBS facet::runtime
  LABELS procedural)
