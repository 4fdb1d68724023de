# The scene model (hierarchy, bounds, cameras, checks) and the render front end on
# the null backend.
facet_add_test(scene_tests
  SOURCES hierarchy_test.cpp camera_test.cpp bounds_test.cpp front_end_test.cpp scene_query_test.cpp
    image_release_test.cpp
  LIBS facet::runtime facet::null
  LABELS scene
  UNITY_SKIP image_release_test.cpp)

# Its own binary: it replaces the global operator new.
facet_add_test(scene_allocation_tests SOURCES allocation_test.cpp LIBS facet::runtime facet::null facet_counting_allocator LABELS scene)

# Transforms with known answers and mirrored winding, rendered on the software backend.
facet_add_test(scene_transform_tests SOURCES transform_winding_test.cpp LIBS facet::runtime facet::soft LABELS scene)
