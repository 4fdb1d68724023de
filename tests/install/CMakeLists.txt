# install.consumer: `cmake --install` this build tree into a scratch prefix and build
# and run tests/consumer against it (see install_consumer.cmake). It needs the whole
# tree built, as ctest after `cmake --build` has it.
if(FACET_FIXED_POINT)
  set(expect_fixed_point 1)
else()
  set(expect_fixed_point 0)
endif()

# Cross builds build the consumer with the same toolchain and run it under the
# emulator; the target's pkg-config also sees libraries that setup-cross.sh
# unpacked outside multiarch.
set(emulator "")
set(extra_pkgconfig "")
if(CMAKE_CROSSCOMPILING)
  string(REPLACE ";" "|" emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  set(extra_pkgconfig /opt/facet-cross/${CMAKE_LIBRARY_ARCHITECTURE}/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/pkgconfig)
endif()
if(PKG_CONFIG_EXECUTABLE)
  set(pkg_config ${PKG_CONFIG_EXECUTABLE})
else()
  find_program(pkg_config pkg-config REQUIRED)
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
    -DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
    -DEMULATOR=${emulator}
    -DPKG_CONFIG=${pkg_config}
    -DEXTRA_PKG_CONFIG_PATH=${extra_pkgconfig}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 300)
