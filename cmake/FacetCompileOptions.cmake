# Compile options shared by every facet target: facet_target_options(<target>).
# -ffp-contract=off everywhere: no fused multiply-add, so float results do not
# depend on which CPU or compiler contracted an expression.
function(facet_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
  if(FACET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_compile_options(-ffp-contract=off)

# AddressSanitizer + UndefinedBehaviorSanitizer for the whole build. Any undefined
# behaviour aborts (no recovery), so a test cannot pass over it. FacetInstall.cmake
# puts the link flags into the installed package, since a program linking these
# static libraries needs the sanitizer runtimes too.
set(FACET_SANITIZER_LINK_FLAGS -fsanitize=address,undefined)
if(FACET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(${FACET_SANITIZER_LINK_FLAGS})
endif()

# facet_unity_build(<target> [SKIP <sources...>]): compiles the target's sources
# in batches, each batch one translation unit, so the headers and the inline
# code they share (GLM, tinygltf and nlohmann-json, the scene types) are compiled
# once a batch instead of once a file. Only for the libraries whose files share a
# lot; the sources named in SKIP stay files of their own: those that must be
# objects of their own (the per-pixel code tests/cross checks object by object)
# or that cannot share a unit (an implementation define before an include).
# FACET_UNITY_BUILD=OFF compiles every file alone, as a developer may prefer when
# editing one file of such a library again and again.
option(FACET_UNITY_BUILD "Compile the large libraries in batches of files (less to compile)" ON)
function(facet_unity_build target)
  cmake_parse_arguments(ARG "" "" "SKIP" ${ARGN})
  if(NOT FACET_UNITY_BUILD)
    return()
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  if(ARG_SKIP)
    set_source_files_properties(${ARG_SKIP} TARGET_DIRECTORY ${target} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endfunction()
