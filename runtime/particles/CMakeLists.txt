# facet::particles: emitters, affectors, the fixed-step simulation, the
# billboard geometry, presets, the scene's systems. The description they run
# is scene data (runtime/scene/particle_desc.h).
facet_runtime_library(particles
  SOURCES particle_pool.cpp emitter.cpp particle_system.cpp validate_particles.cpp
    forces.cpp over_life.cpp collision.cpp
    presets.cpp particle_geometry.cpp scene_particles.cpp simulation_cost.cpp sprites.cpp
  USES facet_scene facet_backend_api facet_math facet_core)
facet_unity_build(facet_particles)
