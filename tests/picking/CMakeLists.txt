# Picking (runtime/picking/): rays from pixels, ray tests, the hierarchy, hits on
# posed scenes with analytic answers.
facet_add_test(picking_tests SOURCES pick_ray_test.cpp pick_scene_test.cpp LIBS facet::runtime LABELS picking)

# Its own binary: it replaces the global operator new.
facet_add_test(picking_allocation_tests SOURCES allocation_test.cpp LIBS facet::runtime facet_counting_allocator
  LABELS picking)

# Picking against what the software backend draws, pixel by pixel.
facet_add_test(picking_render_tests SOURCES render_agreement_test.cpp LIBS facet::runtime facet::soft LABELS picking)

# The same on DamagedHelmet, where the glTF corpus is (tests/CMakeLists.txt).
if(FACET_HAVE_GLTF_CORPUS AND TARGET facet_gltf)
  facet_add_test(picking_helmet_tests SOURCES helmet_agreement_test.cpp LIBS facet::runtime facet::soft facet::gltf
    LABELS picking gltf)
endif()
