facet_add_test(soft_raster_tests
  SOURCES
    raster_test_util.cpp
    anti_aliasing_test.cpp
    blend_test.cpp
    clear_test.cpp
    color_pipeline_test.cpp
    coverage_test.cpp
    deform_scene.cpp
    deform_test.cpp
    depth_tiles_test.cpp
    draw_order_test.cpp
    dynamic_mesh_test.cpp
    every_path_scene.cpp
    edge_stepper_test.cpp
    hostile_values_test.cpp
    lighting_test.cpp
    line_point_test.cpp
    perspective_test.cpp
    pipeline_test.cpp
    pixel_lighting_test.cpp
    snap_test.cpp
    span_shader_test.cpp
    texture_filter_test.cpp
    texture_test.cpp
    triangle_setup_test.cpp
    validation_test.cpp
    visibility_test.cpp
  LIBS facet::soft facet::null
  LABELS soft bitexact
  UNITY_SKIP deform_test.cpp draw_order_test.cpp line_point_test.cpp texture_test.cpp)

# Its own binary: the counting allocator replaces the global operator new.
facet_add_test(soft_allocation_tests SOURCES allocation_test.cpp deform_scene.cpp every_path_scene.cpp LIBS facet::soft facet_counting_allocator LABELS soft)

# Deformation against double: bounds, not bits, each build its own.
facet_add_test(soft_deform_tests SOURCES deform_precision_test.cpp LIBS facet::soft LABELS soft)
