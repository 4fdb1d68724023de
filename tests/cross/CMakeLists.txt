# Checks of cross builds (only configured when cross-compiling):
#  cross.target_binaries  every binary is target ELF and links target libraries only
#  cross.integer_pixels   the per-pixel code calls no soft-float helper, no libm
if(NOT CMAKE_CROSSCOMPILING)
  return()
endif()

if(CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
  set(elf_machine AArch64)
else()
  set(elf_machine ARM)
endif()
find_program(target_readelf ${CMAKE_LIBRARY_ARCHITECTURE}-readelf REQUIRED)
add_test(NAME cross.target_binaries
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-target-binaries.sh ${PROJECT_BINARY_DIR} ${elf_machine}
          ${CMAKE_LIBRARY_ARCHITECTURE} ${target_readelf})
set_tests_properties(cross.target_binaries PROPERTIES LABELS "cross")

# The per-pixel stage: span walking, depth, varyings, texels, encoding, dither;
# triangle setup (integer from the snapped vertex on); pixel formats. In the
# fixed-point build snapping too is integer.
set(per_pixel_sources span_rasterizer.cpp span_interpolation.cpp triangle_setup.cpp line_rasterizer.cpp point_rasterizer.cpp
  soft_texture.cpp texture_lod.cpp pixel_format.cpp sample_resolve.cpp)
if(FACET_FIXED_POINT)
  list(APPEND per_pixel_sources snap.cpp clipper.cpp)
endif()
string(REPLACE ";" "|" per_pixel_regex "${per_pixel_sources}")
add_test(NAME cross.integer_pixels
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-integer-pixels.sh ${CMAKE_NM} "${per_pixel_sources}"
          "$<FILTER:$<TARGET_OBJECTS:facet_soft>,INCLUDE,/(${per_pixel_regex})\\.o$>"
          "$<FILTER:$<TARGET_OBJECTS:facet_backend_api>,INCLUDE,/(${per_pixel_regex})\\.o$>"
  COMMAND_EXPAND_LISTS)
set_tests_properties(cross.integer_pixels PROPERTIES LABELS "cross")
