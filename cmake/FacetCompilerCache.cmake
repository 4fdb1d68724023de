# Compiles through ccache (Debian's ccache) when it is installed and the build did
# not choose a launcher itself: FACET_CCACHE=OFF turns it off.
#
# The settings make a fresh clone at another path hit what an earlier build
# cached (docs/BUILDING.md, "Compiler cache"):
# - base_dir = the source tree, so the absolute paths CMake writes (sources,
#   -I, -include of a precompiled header) hash as paths relative to the build
#   directory; no absolute path of the tree may go into a -D value for the same
#   reason (the tests read theirs at run time: tests/support/test_paths.h);
# - hash_dir = false, so -g builds do not hash the working directory (their
#   debug information then names the directory of the build that was cached);
# - sloppiness for precompiled headers: their defines, __TIME__-style macros and
#   the headers' file times are not part of a hit.
# The cache itself stays where ccache keeps it (~/.cache/ccache, or CCACHE_DIR).
option(FACET_CCACHE "Compile through ccache when it is installed" ON)

if(FACET_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(FACET_CCACHE_PROGRAM ccache)
  if(FACET_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env
        CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
        CCACHE_NOHASHDIR=1
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${FACET_CCACHE_PROGRAM})
    message(STATUS "Compiler cache: ${FACET_CCACHE_PROGRAM} (FACET_CCACHE=OFF turns it off)")
  endif()
endif()
