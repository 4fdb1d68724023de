# facet::core: errors, checks, handle pools, random numbers; uses nothing of
# facet's. Every runtime library links it, so it carries what all of them and
# their consumers need: the project root on the include path, C++20 and the
# choice of facet::real (FACET_FIXED_POINT).
facet_runtime_library(core SOURCES error.cpp check.cpp)
target_include_directories(facet_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/facet>)
target_compile_definitions(facet_core PUBLIC FACET_FIXED_POINT=$<BOOL:${FACET_FIXED_POINT}>)
target_compile_features(facet_core PUBLIC cxx_std_20)  # consumers of the installed package too
facet_unity_build(facet_core)
