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
  SOURCES corpus_test.cpp validator_test.cpp loader_test.cpp animation_loader_test.cpp corpus_files.cpp scene_checks.cpp
    gltf_builder.cpp
  LIBS facet::gltf facet::png
  LABELS gltf)
target_include_directories(gltf_tests SYSTEM PRIVATE ${FACET_NLOHMANN_JSON_INCLUDE_DIR})
target_compile_definitions(gltf_tests PRIVATE FACET_GLTF_CORPUS="${FACET_GLTF_CORPUS}")
