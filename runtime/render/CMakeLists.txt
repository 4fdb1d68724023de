target_sources(facet_runtime PRIVATE front_end.cpp particle_draws.cpp image.cpp mipmaps.cpp pixel_format.cpp rotation.cpp validate.cpp)
