# Particle systems: emitter distributions, affectors against closed forms,
# fixed-step determinism, pools, billboards through the front end.
facet_add_test(particle_tests
  SOURCES emitter_test.cpp physics_test.cpp system_test.cpp geometry_test.cpp front_end_particles_test.cpp
    simulation_cost_test.cpp
  LIBS facet::runtime facet::null
  LABELS particles bitexact)
facet_add_test(particle_allocation_tests
  SOURCES allocation_test.cpp
  LIBS facet::runtime facet_counting_allocator
  LABELS particles)
# Particles through the render front end on the software backend: coverage,
# every visibility mode, determinism, depth.
facet_add_test(particle_render_tests
  SOURCES render_test.cpp
  LIBS facet::runtime facet::soft
  LABELS particles bitexact)
