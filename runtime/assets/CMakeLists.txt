# facet::assets: what makes scenes and checks them whole: procedural meshes
# (primitives.h), procedural textures (procedural/), validate_scene, which
# applies each part's own rules (the contract's, the clips', the emitters').
# gltf/ is a library of its own, facet::gltf, above this one.
facet_runtime_library(assets SOURCES primitives.cpp validate_scene.cpp
  USES facet_particles facet_animation facet_scene facet_backend_api facet_math facet_core)
add_subdirectory(procedural)
facet_unity_build(facet_assets)
if(FACET_WITH_GLTF)
  add_subdirectory(gltf)
endif()
