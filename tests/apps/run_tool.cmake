# Runs one facet-* tool and checks what it did: cmake -P run_tool.cmake with
#   TOOL            the program
#   ARGS            its arguments, separated by "|" (";" would split the -D value)
#   EMULATOR        optional: CMAKE_CROSSCOMPILING_EMULATOR, for cross builds
#   EXPECT_STATUS   the exit status it must return
#   EXPECT_STDOUT   optional: a regular expression stdout must match
#   EXPECT_STDERR   optional: a regular expression stderr must match
#   EXPECT_FILE     optional: a PNG file it must create (removed before the run)
string(REPLACE "|" ";" args "${ARGS}")
if(EXPECT_FILE)
  file(REMOVE "${EXPECT_FILE}")
endif()
execute_process(COMMAND ${EMULATOR} "${TOOL}" ${args}
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit status ${status}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT status STREQUAL EXPECT_STATUS)
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}'")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}'")
endif()
if(EXPECT_FILE)
  if(NOT EXISTS "${EXPECT_FILE}")
    message(FATAL_ERROR "${EXPECT_FILE} was not written")
  endif()
  file(READ "${EXPECT_FILE}" signature LIMIT 8 HEX)
  if(NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${EXPECT_FILE} is not a PNG file (starts ${signature})")
  endif()
endif()
