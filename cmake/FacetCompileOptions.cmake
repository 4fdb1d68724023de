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
# code they share (GoogleTest, GLM, tinygltf and nlohmann-json, the scene types)
# are compiled once a batch instead of once a file. The sources named in SKIP
# stay files of their own: those that must be objects of their own (the
# per-pixel code tests/cross checks object by object), that cannot share a unit
# (an implementation define before an include), or whose anonymous-namespace
# names repeat another file's.
#
# The batches are facet's own files, not CMake's UNITY_BUILD: CMake's include
# each source by its absolute path, which differs in every clone, so ccache
# could not share them (docs/BUILDING.md). Ours include "runtime/core/x.cpp",
# found through the project root every target has on its include path.
# FACET_UNITY_BUILD=OFF compiles every file alone, as a developer may prefer
# when editing one file of such a target again and again.
option(FACET_UNITY_BUILD "Compile the large targets in batches of files (less to compile)" ON)
set(FACET_UNITY_BATCH_SIZE 6)

function(facet_unity_build target)
  cmake_parse_arguments(ARG "" "" "SKIP" ${ARGN})
  if(NOT FACET_UNITY_BUILD)
    return()
  endif()
  get_target_property(sources ${target} SOURCES)
  get_target_property(target_dir ${target} SOURCE_DIR)
  set(skipped)
  foreach(file ${ARG_SKIP})
    get_filename_component(file "${file}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND skipped "${file}")
  endforeach()
  set(batch_files)
  set(kept)  # what still compiles alone: skipped files, headers, other targets' objects
  set(batch "")
  set(in_batch 0)
  set(batch_index 0)
  foreach(source ${sources})
    if(source MATCHES "^\\$<" OR NOT source MATCHES "\\.cpp$")
      list(APPEND kept "${source}")
      continue()
    endif()
    get_filename_component(path "${source}" ABSOLUTE BASE_DIR "${target_dir}")
    if(path IN_LIST skipped)
      list(APPEND kept "${source}")
      continue()
    endif()
    file(RELATIVE_PATH relative "${PROJECT_SOURCE_DIR}" "${path}")
    string(APPEND batch "#include \"${relative}\"\n")
    math(EXPR in_batch "${in_batch} + 1")
    if(in_batch EQUAL FACET_UNITY_BATCH_SIZE)
      _facet_write_unity_batch(${target} ${batch_index} "${batch}" batch_files)
      math(EXPR batch_index "${batch_index} + 1")
      set(batch "")
      set(in_batch 0)
    endif()
  endforeach()
  if(in_batch GREATER 0)
    _facet_write_unity_batch(${target} ${batch_index} "${batch}" batch_files)
  endif()
  # The batched files leave the target's sources (a source property would reach
  # every target of the directory that shares the file).
  set_property(TARGET ${target} PROPERTY SOURCES ${kept} ${batch_files})
endfunction()

# One batch file, written only when its text changes (no rebuild on a configure).
function(_facet_write_unity_batch target index text out_list)
  set(file "${CMAKE_CURRENT_BINARY_DIR}/${target}_unity/batch_${index}.cpp")
  set(old "")
  set(text "// A unity batch of ${target} (facet_unity_build, cmake/FacetCompileOptions.cmake).\n${text}")
  if(EXISTS "${file}")
    file(READ "${file}" old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE "${file}" "${text}")
  endif()
  set(${out_list} ${${out_list}} "${file}" PARENT_SCOPE)
endfunction()
