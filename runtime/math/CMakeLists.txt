# facet::math: fixed point, real, trig, transforms and Perlin noise. fixed.h,
# fixed_vec.h and sin_table.h are header-only; gen_sin_table.py regenerates
# sin_table.h offline.
facet_runtime_library(math SOURCES noise.cpp trig.cpp transform.cpp USES facet_core glm::glm)
facet_unity_build(facet_math)
