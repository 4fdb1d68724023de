# Pixel formats, images and output rotation (runtime), PNG files and the golden-image harness (facet::png).
facet_add_test(render_image_tests
  SOURCES pixel_format_test.cpp image_test.cpp rotation_test.cpp
  LIBS facet::runtime
  LABELS render)

if(FACET_WITH_PNG)
  facet_add_test(png_io_tests
    SOURCES png_io_test.cpp
    LIBS facet::png PNG::PNG
    LABELS render png)
  # bitexact too: its comparisons count in the golden total that .ci/run
  # checks is the same on every CPU, and armhf runs only the bitexact label.
  facet_add_test(golden_harness_tests
    SOURCES golden_harness_test.cpp
    LIBS facet_golden_harness
    LABELS render png golden bitexact)
endif()
