target_sources(facet_runtime PRIVATE front_end.cpp particle_draws.cpp)
