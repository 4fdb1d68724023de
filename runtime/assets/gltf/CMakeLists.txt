# facet::gltf: the glTF 2.0 loader. tinygltf, nlohmann-json and stb_image are
# Debian's header-only packages (libtinygltf-dev, nlohmann-json3-dev, libstb-dev)
# compiled into this library, so a cross build needs only their headers (armel
# cannot install Debian's shared libtinygltf beside the host's: toolchains/).
find_path(FACET_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_path(FACET_NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)
find_path(FACET_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

add_library(facet_gltf
  gltf_accessors.cpp gltf_animations.cpp gltf_buffer_sources.cpp gltf_document.cpp gltf_files.cpp gltf_glb.cpp gltf_images.cpp gltf_json_depth.cpp gltf_json_types.cpp
  gltf_loader.cpp gltf_materials.cpp gltf_meshes.cpp gltf_morph_targets.cpp gltf_nodes.cpp gltf_particles.cpp
  gltf_sampled_images.cpp gltf_skin_attributes.cpp gltf_skins.cpp gltf_tinygltf.cpp json_reader.cpp)
add_library(facet::gltf ALIAS facet_gltf)
set_target_properties(facet_gltf PROPERTIES EXPORT_NAME gltf OUTPUT_NAME facet_gltf)
facet_target_options(facet_gltf)
target_link_libraries(facet_gltf PUBLIC facet_assets)
add_dependencies(facet_gltf facet_layers_check)
target_include_directories(facet_gltf SYSTEM PRIVATE
  ${FACET_TINYGLTF_INCLUDE_DIR} ${FACET_NLOHMANN_JSON_INCLUDE_DIR} ${FACET_STB_INCLUDE_DIR})
# TINYGLTF_NO_FS: tinygltf never opens a file itself, only through the checked
# callbacks of gltf_files.cpp. TINYGLTF_NO_STB_IMAGE(_WRITE): images go to facet's
# decoder (gltf_images.cpp), which sizes them against the budget before decoding.
target_compile_definitions(facet_gltf PRIVATE TINYGLTF_NO_FS TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
# tinygltf (with nlohmann-json) is most of what every file of the loader compiles:
# precompiled once. Not for gltf_tinygltf.cpp, which compiles the implementation
# half of the same header (TINYGLTF_IMPLEMENTATION before the include).
target_precompile_headers(facet_gltf PRIVATE <tiny_gltf.h> <nlohmann/json.hpp>)
set_source_files_properties(gltf_tinygltf.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
facet_unity_build(facet_gltf SKIP ${CMAKE_CURRENT_SOURCE_DIR}/gltf_tinygltf.cpp)
