# The glTF loader (facet::gltf): the public glTF corpus (sample models, the asset
# generator's conformance models, tinygltf's test inputs, the Khronos
# validator's malformed files with its verdicts) and synthetic files written by
# the tests themselves (gltf_builder.h). The corpus is not part of this
# repository: FACET_GLTF_CORPUS points at it, and its tests skip, saying so,
# where it is missing (a consumer checkout).
set(FACET_GLTF_CORPUS "${PROJECT_SOURCE_DIR}/../shared/gltf" CACHE PATH
    "The glTF test corpus (sample-assets/, asset-generator/, validator/, tinygltf-models/)")
find_path(FACET_NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)

facet_add_test(gltf_tests
  SOURCES corpus_test.cpp validator_test.cpp loader_test.cpp hostile_test.cpp animation_loader_test.cpp particle_loader_test.cpp
    corpus_files.cpp scene_checks.cpp gltf_builder.cpp
  LIBS facet::gltf facet::png
  LABELS gltf)
target_include_directories(gltf_tests SYSTEM PRIVATE ${FACET_NLOHMANN_JSON_INCLUDE_DIR})
target_compile_definitions(gltf_tests PRIVATE FACET_GLTF_CORPUS="${FACET_GLTF_CORPUS}")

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
