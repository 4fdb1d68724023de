target_sources(facet_runtime PRIVATE image.cpp pixel_format.cpp validate.cpp)
