# Sources of runtime/math (fixed point, trig, transforms). fixed.h, fixed_vec.h and
# sin_table.h are header-only; gen_sin_table.py regenerates sin_table.h offline.
target_sources(facet_runtime PRIVATE noise.cpp trig.cpp transform.cpp)
