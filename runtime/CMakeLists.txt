# facet::runtime: the platform-free core (errors, math, render contract, assets).
add_library(facet_runtime)
add_library(facet::runtime ALIAS facet_runtime)
set_target_properties(facet_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME facet_runtime)
facet_target_options(facet_runtime)
target_include_directories(facet_runtime PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/facet>)
target_link_libraries(facet_runtime PUBLIC glm::glm)
target_compile_definitions(facet_runtime PUBLIC FACET_FIXED_POINT=$<BOOL:${FACET_FIXED_POINT}>)
target_compile_features(facet_runtime PUBLIC cxx_std_20)  # consumers of the installed package too

add_subdirectory(core)
add_subdirectory(math)
add_subdirectory(backend)
add_subdirectory(render)
add_subdirectory(assets)
add_subdirectory(scene)
add_subdirectory(animation)
add_subdirectory(particles)

# pixel_format.cpp is per-pixel code: tests/cross checks its object alone.
facet_unity_build(facet_runtime SKIP ${CMAKE_CURRENT_SOURCE_DIR}/backend/pixel_format.cpp)
