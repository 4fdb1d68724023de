# facet::soft: the software scanline renderer.
add_library(facet_soft
  band_workers.cpp
  clipper.cpp
  deform.cpp
  deform_arena.cpp
  deform_math.cpp
  depth_tiles.cpp
  color_pipeline.cpp
  line_rasterizer.cpp
  pixel_lighting.cpp
  point_rasterizer.cpp
  raster_context.cpp
  sample_resolve.cpp
  snap.cpp
  soft_backend.cpp
  soft_mesh.cpp
  soft_texture.cpp
  specular_power.cpp
  span_interpolation.cpp
  span_rasterizer.cpp
  texture_lod.cpp
  triangle_setup.cpp
  vertex_stage.cpp)
add_library(facet::soft ALIAS facet_soft)
set_target_properties(facet_soft PROPERTIES EXPORT_NAME soft OUTPUT_NAME facet_soft)
facet_target_options(facet_soft)
find_package(Threads REQUIRED)
target_link_libraries(facet_soft PUBLIC facet::runtime PRIVATE Threads::Threads)
