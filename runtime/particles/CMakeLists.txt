# Sources of runtime/particles (emitters, affectors, the fixed-step simulation,
# the billboard geometry, presets, the scene's systems). particle_desc.h is
# header-only.
target_sources(facet_runtime PRIVATE
  particle_pool.cpp emitter.cpp particle_system.cpp validate_particles.cpp
  forces.cpp over_life.cpp collision.cpp
  presets.cpp particle_geometry.cpp scene_particles.cpp simulation_cost.cpp sprites.cpp)
