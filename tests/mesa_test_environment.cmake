# The environment a test that runs Mesa (the GLES2 backend on EGL or OSMesa)
# needs. include() it, then:
#
#   FACET_MESA_ENVIRONMENT               NAME=VALUE list for the ENVIRONMENT property
#   FACET_MESA_ENVIRONMENT_MODIFICATION  list for ENVIRONMENT_MODIFICATION
#   facet_mesa_test_properties(<test>...)  appends both to each test's properties
#
# Everywhere: Mesa's software rasterizer (LIBGL_ALWAYS_SOFTWARE=1, llvmpipe,
# even where a GPU driver is installed), held to OpenGL ES 2.0
# (MESA_GLES_VERSION_OVERRIDE=2.0), on EGL's surfaceless platform.
#
# In sanitizer builds (FACET_SANITIZE) also what LeakSanitizer needs to leave
# Mesa's allocations alone (.ci/lsan-mesa.supp says why): the suppression file,
# and the DRI driver preloaded so that eglTerminate's dlclose keeps it mapped,
# with ASan told not to insist on coming first in the library list (appended to
# the preset's ASAN_OPTIONS).
set(FACET_MESA_ENVIRONMENT LIBGL_ALWAYS_SOFTWARE=1 MESA_GLES_VERSION_OVERRIDE=2.0 EGL_PLATFORM=surfaceless)
set(FACET_MESA_ENVIRONMENT_MODIFICATION "")
if(FACET_SANITIZE)
  list(APPEND FACET_MESA_ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/.ci/lsan-mesa.supp")
  find_file(FACET_MESA_DRI_DRIVER swrast_dri.so
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib64/dri /usr/lib/dri /usr/local/lib/dri
    NO_DEFAULT_PATH DOC "Mesa's DRI driver, preloaded in sanitizer builds (.ci/lsan-mesa.supp)")
  if(FACET_MESA_DRI_DRIVER)
    list(APPEND FACET_MESA_ENVIRONMENT "LD_PRELOAD=${FACET_MESA_DRI_DRIVER}")
    list(APPEND FACET_MESA_ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::verify_asan_link_order=0")
  endif()
endif()

function(facet_mesa_test_properties)
  foreach(test IN LISTS ARGN)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT ${FACET_MESA_ENVIRONMENT})
    if(FACET_MESA_ENVIRONMENT_MODIFICATION)
      set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT_MODIFICATION ${FACET_MESA_ENVIRONMENT_MODIFICATION})
    endif()
  endforeach()
endfunction()
