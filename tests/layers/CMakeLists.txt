# The layer order of runtime/, backends/ and apps/ (scripts/check-layers.py):
#  layers.check      every include of the source tree keeps to it (as the build checks)
#  layers.checker.*  the checker refuses an include against the order, a cycle and an
#                    unplaced folder, naming the file, the line and the rule (temporary trees)
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
add_test(NAME layers.check
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME layers.checker
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py
          ${PROJECT_SOURCE_DIR}/scripts/check-layers.py)
set_tests_properties(layers.check layers.checker PROPERTIES LABELS layers)
