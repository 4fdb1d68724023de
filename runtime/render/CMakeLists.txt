# facet::render: the render front end (a scene's resources uploaded, culled,
# ordered and drawn through a Backend; the particle systems' dynamic meshes).
# The top of the runtime: it may use every folder below.
facet_runtime_library(render SOURCES front_end.cpp particle_draws.cpp
  USES facet_assets facet_particles facet_animation facet_scene facet_backend_api facet_math facet_core)
facet_unity_build(facet_render)
