# The camera layer's pure code (backends/camera): the Y'CbCr rule, the frame
# layouts, and MJPEG frames from files where libjpeg is built in.
facet_add_test(camera_convert_tests SOURCES camera_convert_test.cpp LIBS facet::camera LABELS camera bitexact)
if(FACET_HAVE_JPEG)
  facet_add_test(camera_mjpeg_tests SOURCES mjpeg_test.cpp LIBS facet::camera LABELS camera bitexact)
endif()
if(FACET_HAVE_V4L2)
  facet_add_test(camera_texture_tests SOURCES camera_texture_test.cpp LIBS facet::camera facet::soft LABELS camera)
endif()
