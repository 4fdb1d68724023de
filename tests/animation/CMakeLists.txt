# Keyframes, the player, clips from code, skinned and morphed draws through the front end.
facet_add_test(animation_tests
  SOURCES sampling_test.cpp player_test.cpp clip_builder_test.cpp front_end_animation_test.cpp
  LIBS facet::runtime facet::null
  LABELS animation bitexact)
facet_add_test(animation_allocation_tests
  SOURCES player_allocation_test.cpp
  LIBS facet::runtime facet_counting_allocator
  LABELS animation)
# The pose reference test reads the sample models of tests/data/animation
# through facet::gltf, and again itself with nlohmann-json.
if(TARGET facet_gltf)
  target_sources(animation_tests PRIVATE pose_reference_test.cpp)
  target_link_libraries(animation_tests PRIVATE facet::gltf)
  target_include_directories(animation_tests SYSTEM PRIVATE ${FACET_NLOHMANN_JSON_INCLUDE_DIR})
endif()
