# install.consumer: `cmake --install` this build tree into a scratch prefix and build
# and run tests/consumer against it (see install_consumer.cmake). It needs the whole
# tree built, as ctest after `cmake --build` has it.
if(FACET_FIXED_POINT)
  set(expect_fixed_point 1)
else()
  set(expect_fixed_point 0)
endif()

add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND}
    -DFACET_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DFACET_CONFIG=$<CONFIG>
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCONSUMER_DIR=${PROJECT_SOURCE_DIR}/tests/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DINSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DEXPECT_FIXED_POINT=${expect_fixed_point}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 300)
