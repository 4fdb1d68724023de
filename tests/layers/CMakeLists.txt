# The layer order of runtime/, backends/ and apps/ (scripts/check-layers.py):
#  layers.check          every include of the source tree keeps to it (as the build checks)
#  layers.checker        the checker refuses an include against the order, a cycle and an
#                        unplaced folder, naming the file, the line and the rule (temporary trees)
#  layers.link_closure   each runtime library's calls are defined by what it links
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
add_test(NAME layers.check
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME layers.checker
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py
          ${PROJECT_SOURCE_DIR}/scripts/check-layers.py)
set_tests_properties(layers.check layers.checker PROPERTIES LABELS layers)

# layers.link_closure: what each runtime library's objects call is defined by the
# libraries it links (nm over the archives), so the CMake links say the truth.
set(runtime_libraries core math backend_api scene animation particles assets render input loop)
foreach(optional gltf config)
  if(TARGET facet_${optional})
    list(APPEND runtime_libraries ${optional})
  endif()
endforeach()
set(closure_arguments)
foreach(library IN LISTS runtime_libraries)
  get_target_property(used facet_${library} INTERFACE_LINK_LIBRARIES)
  list(FILTER used INCLUDE REGEX "^facet_")
  list(TRANSFORM used REPLACE "^facet_" "")
  list(JOIN used "," used)
  list(APPEND closure_arguments "${library}=$<TARGET_FILE:facet_${library}>:${used}")
endforeach()
add_test(NAME layers.link_closure
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_link_closure.py ${CMAKE_NM} ${closure_arguments})
set_tests_properties(layers.link_closure PROPERTIES LABELS layers)
