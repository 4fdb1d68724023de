# Fuzz targets. Each is built twice: as a replay test that ctest runs in every
# build (seeds, their prefixes and seeded mutations), and, with -DFACET_FUZZ=ON
# and clang, as a libFuzzer binary:
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DFACET_FUZZ=ON
#   cmake --build build/fuzz --target png_fuzz
#   build/fuzz/tests/fuzz/png_fuzz -max_total_time=60 tests/fuzz/corpus/png
if(NOT TARGET facet_png)
  return()
endif()

add_executable(png_fuzz_replay png_decode_fuzz.cpp replay_main.cpp)
facet_target_options(png_fuzz_replay)
target_link_libraries(png_fuzz_replay PRIVATE facet::png)
add_test(NAME fuzz.png_replay COMMAND png_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/png)
set_tests_properties(fuzz.png_replay PROPERTIES LABELS fuzz)

if(FACET_FUZZ)
  add_executable(png_fuzz png_decode_fuzz.cpp)
  facet_target_options(png_fuzz)
  target_compile_options(png_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(png_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(png_fuzz PRIVATE facet::png)
endif()
