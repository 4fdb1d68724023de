# facet::scene: the scene model (data, meshes, clips and emitters as data,
# hierarchy, bounds, cameras, queries). scene.h, animation_clip.h and
# particle_desc.h are header-only.
facet_runtime_library(scene
  SOURCES bounds.cpp camera.cpp hierarchy.cpp index_narrowing.cpp mesh_data.cpp scene_query.cpp image_release.cpp
  USES facet_backend_api facet_math facet_core)
facet_unity_build(facet_scene)
