# facet::runtime: the platform-free core, one static library a folder, each
# linking only the folders below it in the layer order that
# scripts/check-layers.py writes down and checks (lowest first):
#   facet::core         runtime/core       errors, checks, handle pools, random numbers
#   facet::math         runtime/math       real, fixed point, trig, transforms, noise
#   facet::backend_api  runtime/backend    the backend contract: types, Backend, validation,
#                                          pixel formats, targets, images, mipmaps, rotation
#   facet::config       runtime/config     the device configuration: JSON file, FACET_* variables,
#                                          flags, origins (FACET_WITH_CONFIG; not in facet::runtime)
#   facet::scene        runtime/scene      the scene model, with its meshes', clips' and emitters' data
#   facet::animation    runtime/animation  sampling, poses, the player, joint matrices
#   facet::particles    runtime/particles  emitters, affectors, the simulation, billboards, presets
#   facet::assets       runtime/assets     procedural meshes and textures, the whole-scene check
#   facet::gltf         runtime/assets/gltf  the glTF 2.0 loader (FACET_WITH_GLTF)
#   facet::render       runtime/render     the render front end
#   facet::picking      runtime/picking    picking by ray
#   facet::input        runtime/input      input events and their fixed-capacity queue
#   facet::loop         runtime/loop       the frame loop's clocks, pacing and statistics
# facet::runtime links them all: what backends/, the apps and an installed
# package's consumers link.

# The include check runs before any runtime file compiles, and again whenever
# a source of runtime/, backends/ or apps/ or the order itself changes.
if(Python3_Interpreter_FOUND)
  file(GLOB_RECURSE facet_layered_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/runtime/*.h ${PROJECT_SOURCE_DIR}/runtime/*.cpp
    ${PROJECT_SOURCE_DIR}/backends/*.h ${PROJECT_SOURCE_DIR}/backends/*.cpp
    ${PROJECT_SOURCE_DIR}/apps/*.h ${PROJECT_SOURCE_DIR}/apps/*.cpp)
  set(facet_layers_stamp ${CMAKE_CURRENT_BINARY_DIR}/layers.stamp)
  add_custom_command(OUTPUT ${facet_layers_stamp}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py
            --root ${PROJECT_SOURCE_DIR} --stamp ${facet_layers_stamp}
    DEPENDS ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${facet_layered_sources}
    COMMENT "Checking includes against the layer order (scripts/check-layers.py)"
    VERBATIM)
  add_custom_target(facet_layers_check DEPENDS ${facet_layers_stamp})
else()
  message(WARNING "No Python 3 interpreter: the includes are not checked against the layer order "
                  "(scripts/check-layers.py)")
  add_custom_target(facet_layers_check)
endif()

# facet_runtime_library(<folder> [NAME <name>] SOURCES <files...> [USES <libraries...>])
# The library facet_<name> (facet::<name>; name defaults to the folder) of one
# runtime folder, linking USES: the libraries of the folders below it that it
# may use. The folder's CMakeLists.txt calls facet_unity_build on it once all
# its sources are in.
function(facet_runtime_library folder)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;USES" ${ARGN})
  if(NOT ARG_NAME)
    set(ARG_NAME ${folder})
  endif()
  set(target facet_${ARG_NAME})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(facet::${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME} OUTPUT_NAME ${target})
  facet_target_options(${target})
  target_link_libraries(${target} PUBLIC ${ARG_USES})
  add_dependencies(${target} facet_layers_check)
endfunction()

add_subdirectory(core)
add_subdirectory(math)
add_subdirectory(backend)
if(FACET_WITH_CONFIG)
  add_subdirectory(config)
endif()
add_subdirectory(scene)
add_subdirectory(animation)
add_subdirectory(particles)
add_subdirectory(assets)
add_subdirectory(render)
add_subdirectory(picking)
add_subdirectory(input)
add_subdirectory(loop)

# Dependents before what they depend on: FacetInstall.cmake writes facet.pc's
# Libs in this order.
add_library(facet_runtime INTERFACE)
add_library(facet::runtime ALIAS facet_runtime)
set_target_properties(facet_runtime PROPERTIES EXPORT_NAME runtime)
target_link_libraries(facet_runtime INTERFACE
  facet_loop facet_input facet_picking facet_render facet_assets facet_particles facet_animation facet_scene facet_backend_api facet_math facet_core)
