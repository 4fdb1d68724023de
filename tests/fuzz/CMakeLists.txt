# Fuzz targets. Each is built twice: as a replay test that ctest runs in every
# build (seeds, their prefixes and seeded mutations), and, with -DFACET_FUZZ=ON
# and clang, as a libFuzzer binary:
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DFACET_FUZZ=ON
#   cmake --build build/fuzz --target png_fuzz
#   build/fuzz/tests/fuzz/png_fuzz -max_total_time=60 tests/fuzz/corpus/png
# The glTF target needs the loader itself instrumented for coverage, so its build
# adds -fsanitize=fuzzer-no-link to every file: scripts/fuzz-gltf.sh.

# facet_add_fuzz_target(<name> SOURCES <files...> LIBS <targets...>
#                       [REPLAY_MAIN <file>] [FUZZER_SOURCES <files...>]):
# <name>_replay always (the sources with REPLAY_MAIN, default replay_main.cpp),
# <name> (libFuzzer, the sources with FUZZER_SOURCES) with FACET_FUZZ.
function(facet_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "REPLAY_MAIN" "SOURCES;LIBS;FUZZER_SOURCES" ${ARGN})
  if(NOT ARG_REPLAY_MAIN)
    set(ARG_REPLAY_MAIN replay_main.cpp)
  endif()
  add_executable(${name}_replay ${ARG_SOURCES} ${ARG_REPLAY_MAIN})
  facet_target_options(${name}_replay)
  target_link_libraries(${name}_replay PRIVATE ${ARG_LIBS})
  if(FACET_FUZZ)
    add_executable(${name} ${ARG_SOURCES} ${ARG_FUZZER_SOURCES})
    facet_target_options(${name})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  endif()
endfunction()

if(TARGET facet_png)
  facet_add_fuzz_target(png_fuzz SOURCES png_decode_fuzz.cpp LIBS facet::png)
  add_test(NAME fuzz.png_replay COMMAND png_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/png)
  set_tests_properties(fuzz.png_replay PROPERTIES LABELS fuzz)
endif()

if(TARGET facet_gltf)
  facet_add_fuzz_target(gltf_fuzz SOURCES gltf_fuzz.cpp LIBS facet::gltf)
  # The structure-aware twin: the same target, its inputs mutated through their
  # JSON (gltf_json_mutator.h), replayed in every build from the same seeds.
  facet_add_fuzz_target(gltf_json_fuzz SOURCES gltf_fuzz.cpp gltf_json_mutator.cpp LIBS facet::gltf
    REPLAY_MAIN json_replay_main.cpp FUZZER_SOURCES gltf_json_fuzz_mutator.cpp)
  foreach(target gltf_json_fuzz_replay gltf_json_fuzz)
    if(TARGET ${target})
      target_include_directories(${target} SYSTEM PRIVATE ${FACET_NLOHMANN_JSON_INCLUDE_DIR})
    endif()
  endforeach()
  # Seeds from the glTF corpus (FACET_GLTF_CORPUS, tests/gltf/CMakeLists.txt):
  # small files that reach every part of the loader (GLB, data URIs, sparse,
  # every primitive mode, skins, cameras, animations, morph targets) and validator
  # inputs with odd accessors.
  # scripts/fuzz-gltf.sh starts libFuzzer from the same list (gltf_seeds.txt).
  set(gltf_seeds
    sample-assets/Box/glTF-Embedded/Box.gltf
    sample-assets/Box/glTF-Binary/Box.glb
    sample-assets/TriangleWithoutIndices/glTF-Embedded/TriangleWithoutIndices.gltf
    sample-assets/SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf
    sample-assets/MeshPrimitiveModes/glTF-Embedded/MeshPrimitiveModes.gltf
    sample-assets/SimpleSkin/glTF-Embedded/SimpleSkin.gltf
    sample-assets/SimpleMorph/glTF-Embedded/SimpleMorph.gltf
    sample-assets/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb
    sample-assets/RiggedSimple/glTF-Binary/RiggedSimple.glb
    sample-assets/BoxAnimated/glTF-Binary/BoxAnimated.glb
    sample-assets/Cameras/glTF-Embedded/Cameras.gltf
    validator/base/data/accessor_data/get_elements_sparse.gltf
    validator/base/data/accessor_data/get_elements_matrix.gltf
    validator/base/data/root/named_objects.gltf
    validator/base/data/mesh_data/joints_no_weights.gltf
    validator/base/data/buffer_view/valid.gltf)
  list(TRANSFORM gltf_seeds PREPEND "${FACET_GLTF_CORPUS}/")
  # And facet's own (corpus/gltf), which the corpus lacks: FACET_particle_emitter.
  # And the hostile files of tests/gltf/hostile (issue 20), which the loader
  # refuses: mutations of them reach the checks that refuse them.
  file(GLOB gltf_own_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/gltf/*.gltf"
    "${PROJECT_SOURCE_DIR}/tests/gltf/hostile/*.gltf")
  list(JOIN gltf_seeds "\n" seed_lines)
  list(JOIN gltf_own_seeds "\n" own_seed_lines)
  string(APPEND seed_lines "\n${own_seed_lines}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/gltf_seeds.txt "${seed_lines}\n")
  if(EXISTS "${FACET_GLTF_CORPUS}/sample-assets/Box/glTF-Binary/Box.glb")
    add_test(NAME fuzz.gltf_replay COMMAND gltf_fuzz_replay ${gltf_seeds})
  else()
    # Reported as skipped, not passed: without seeds there is nothing to replay.
    add_test(NAME fuzz.gltf_replay COMMAND ${CMAKE_COMMAND} -E echo "glTF corpus not found at ${FACET_GLTF_CORPUS}")
    set_tests_properties(fuzz.gltf_replay PROPERTIES SKIP_REGULAR_EXPRESSION "glTF corpus not found")
  endif()
  set_tests_properties(fuzz.gltf_replay PROPERTIES LABELS fuzz)
  # facet's own glTF seeds (corpus/gltf: FACET_particle_emitter, written by
  # scripts/make-particle-samples.py), replayed whether or not the corpus is
  # there.
  add_test(NAME fuzz.gltf_own_seeds_replay COMMAND gltf_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/gltf)
  set_tests_properties(fuzz.gltf_own_seeds_replay PROPERTIES LABELS fuzz)
  add_test(NAME fuzz.gltf_hostile_seeds_replay COMMAND gltf_fuzz_replay ${PROJECT_SOURCE_DIR}/tests/gltf/hostile)
  set_tests_properties(fuzz.gltf_hostile_seeds_replay PROPERTIES LABELS fuzz)
  # Structure mutations of facet's own seeds and of a few corpus files (a GLB
  # among them), where the corpus is.
  set(json_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/gltf ${PROJECT_SOURCE_DIR}/tests/gltf/hostile)
  if(EXISTS "${FACET_GLTF_CORPUS}/sample-assets/Box/glTF-Binary/Box.glb")
    list(APPEND json_seeds ${FACET_GLTF_CORPUS}/sample-assets/Box/glTF-Binary/Box.glb
      ${FACET_GLTF_CORPUS}/sample-assets/SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf
      ${FACET_GLTF_CORPUS}/sample-assets/SimpleSkin/glTF-Embedded/SimpleSkin.gltf
      ${FACET_GLTF_CORPUS}/sample-assets/MeshPrimitiveModes/glTF-Embedded/MeshPrimitiveModes.gltf)
  endif()
  add_test(NAME fuzz.gltf_json_replay COMMAND gltf_json_fuzz_replay ${json_seeds})
  set_tests_properties(fuzz.gltf_json_replay PROPERTIES LABELS fuzz)
endif()

# facet::config: its JSON file, section specs and key texts (config_fuzz.cpp).
# Seeds: the example files and board profiles of docs/config, the refused
# documents of tests/config/refused and the variable texts of corpus/config.
if(TARGET facet_config)
  facet_add_fuzz_target(config_fuzz SOURCES config_fuzz.cpp LIBS facet::config)
  add_test(NAME fuzz.config_replay COMMAND config_fuzz_replay
    ${PROJECT_SOURCE_DIR}/docs/config ${PROJECT_SOURCE_DIR}/docs/config/profiles
    ${PROJECT_SOURCE_DIR}/tests/config/refused ${CMAKE_CURRENT_SOURCE_DIR}/corpus/config)
  set_tests_properties(fuzz.config_replay PROPERTIES LABELS "fuzz;config")
endif()

# The evdev event pipeline (evdev_fuzz.cpp): raw event streams through the
# seam's read loop and a device's translator. Seeds: the host tests' recorded
# streams, written by corpus/make_evdev_seeds.py.
if(TARGET facet_evdev_events)
  facet_add_fuzz_target(evdev_fuzz SOURCES evdev_fuzz.cpp LIBS facet::evdev_events)
  add_test(NAME fuzz.evdev_replay COMMAND evdev_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/evdev)
  set_tests_properties(fuzz.evdev_replay PROPERTIES LABELS "fuzz;evdev")
endif()
# facet::input's record files (input_record_fuzz.cpp): the parser, the round
# trip of what it accepts, and a replay into the gesture recognisers. Seeds:
# corpus/input_record.
facet_add_fuzz_target(input_record_fuzz SOURCES input_record_fuzz.cpp LIBS facet::input)
add_test(NAME fuzz.input_record_replay COMMAND input_record_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/input_record)
set_tests_properties(fuzz.input_record_replay PROPERTIES LABELS "fuzz;input")
