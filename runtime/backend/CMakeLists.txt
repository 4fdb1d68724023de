target_sources(facet_runtime PRIVATE image.cpp mipmaps.cpp pixel_format.cpp rotation.cpp validate.cpp)
