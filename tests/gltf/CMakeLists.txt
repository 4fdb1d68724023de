# The glTF loader (facet::gltf): the public glTF corpus (sample models, the asset
# generator's conformance models, tinygltf's test inputs, the Khronos
# validator's malformed files with its verdicts) and synthetic files written by
# the tests themselves (gltf_builder.h). The corpus is not part of this
# repository: FACET_GLTF_CORPUS points at it, and its tests skip, saying so,
# where it is missing (a consumer checkout).
find_path(FACET_NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)

facet_add_test(gltf_tests
  SOURCES corpus_test.cpp validator_test.cpp loader_test.cpp hostile_test.cpp animation_loader_test.cpp particle_loader_test.cpp
    corpus_files.cpp scene_checks.cpp gltf_builder.cpp
  LIBS facet::gltf facet::png
  LABELS gltf
  UNITY_SKIP animation_loader_test.cpp particle_loader_test.cpp hostile_test.cpp)
target_include_directories(gltf_tests SYSTEM PRIVATE ${FACET_NLOHMANN_JSON_INCLUDE_DIR})

# The particle samples (apps/samples/particles) and the fuzz seed are what
# scripts/make-particle-samples.py writes, and every FACET_particle_emitter in
# them passes docs/schema/FACET_particle_emitter.schema.json (Debian's
# python3-jsonschema, scripts/install-deps.sh; the test skips without it). Host
# Python: these read files only, so they run in cross builds too.
find_program(FACET_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FACET_PYTHON3 python3)
if(FACET_PYTHON3)
  add_test(NAME gltf.particle_samples_up_to_date
    COMMAND ${FACET_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/make-particle-samples.py --check)
  add_test(NAME gltf.particle_samples_match_schema
    COMMAND ${FACET_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_particle_schema.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(gltf.particle_samples_up_to_date gltf.particle_samples_match_schema PROPERTIES LABELS gltf)
  set_tests_properties(gltf.particle_samples_match_schema PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The hostile files (hostile/, issue 20: wrapping offsets, deep JSON and
# hierarchies, a cycle, an overflowing version, strips and fans and particle
# emitters past the memory budget) through facet-render: each exits 3 with the
# reason on stderr, never a crash. They are also fuzz seeds (tests/fuzz).
if(TARGET facet-render)
  set(hostile_dir ${CMAKE_CURRENT_SOURCE_DIR}/hostile)
  set(hostile_cases
    "accessor_offset_wraps=/accessors/0/byteOffset: 18446744073709551600 is not a whole number"
    "buffer_view_offset_wraps=/bufferViews/0/byteOffset: 18446744073709551600 is not a whole number"
    "version_overflow=/asset/version: '9999999999999.0' is not a version"
    "deep_extras=nests arrays and objects deeper than 128 levels"
    "deep_node_chain=/nodes/1024: .*deeper than facet's limit of 1024"
    "node_cycle=cycle in the node hierarchy"
    "huge_strip=/meshes/0/primitives/0: 60000000 indices after expanding a triangle strip.*memory budget"
    "huge_fan=/meshes/0/primitives/0: 60000000 indices after expanding a triangle fan.*memory budget"
    "many_large_emitters=FACET_particle_emitter: capacity 65536 particles.*memory budget")
  foreach(entry ${hostile_cases})
    string(REGEX MATCH "^[^=]+" case "${entry}")
    string(REGEX REPLACE "^[^=]+=" "" reason "${entry}")
    add_test(NAME gltf.hostile_render.${case}
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:facet-render>
        "-DARGS=${hostile_dir}/${case}.gltf|--out|${CMAKE_CURRENT_BINARY_DIR}/hostile_${case}.png"
        "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DEXPECT_STATUS=3 "-DEXPECT_STDERR=${case}.gltf: .*${reason}"
        -P ${PROJECT_SOURCE_DIR}/tests/apps/run_tool.cmake)
    set_tests_properties(gltf.hostile_render.${case} PROPERTIES LABELS "gltf;apps")
  endforeach()
  # The huge strip in half a GiB of address space: refused from its sizes before
  # anything large is allocated, so the bound is never reached (before, the
  # expansion took gigabytes). Not under ASan, whose shadow memory reserves
  # terabytes of address space, nor under an emulator.
  if(NOT FACET_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
    add_test(NAME gltf.hostile_render.huge_strip_bounded_memory
      COMMAND ${CMAKE_COMMAND} -DTOOL=/bin/sh
        "-DARGS=-c|ulimit -v 524288 && exec $0 $@|$<TARGET_FILE:facet-render>|${hostile_dir}/huge_strip.gltf|--out|${CMAKE_CURRENT_BINARY_DIR}/hostile_bounded.png"
        -DEXPECT_STATUS=3 "-DEXPECT_STDERR=huge_strip.gltf: .*memory budget"
        -P ${PROJECT_SOURCE_DIR}/tests/apps/run_tool.cmake)
    set_tests_properties(gltf.hostile_render.huge_strip_bounded_memory PROPERTIES LABELS "gltf;apps")
  endif()
endif()
