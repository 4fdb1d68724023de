# facet::camera: camera frames as textures. The Y'CbCr rule and the frame
# conversions are pure code, always built; the MJPEG decoder needs libjpeg
# (FACET_WITH_JPEG), the V4L2 capture the kernel's headers (FACET_WITH_V4L2).
add_library(facet_camera ycbcr_rule.cpp frame_convert.cpp)
add_library(facet::camera ALIAS facet_camera)
set_target_properties(facet_camera PROPERTIES EXPORT_NAME camera OUTPUT_NAME facet_camera)
facet_target_options(facet_camera)
target_link_libraries(facet_camera PUBLIC facet::runtime)
if(FACET_HAVE_JPEG)
  target_sources(facet_camera PRIVATE mjpeg_decoder.cpp)
  target_link_libraries(facet_camera PRIVATE JPEG::JPEG)
  if(FACET_JCONFIG_DIR)
    target_include_directories(facet_camera SYSTEM PRIVATE ${FACET_JCONFIG_DIR})
  endif()
  target_compile_definitions(facet_camera PUBLIC FACET_CAMERA_HAS_JPEG=1)
endif()
# The capture and the camera texture: V4L2 through the kernel's headers alone.
if(FACET_HAVE_V4L2)
  target_sources(facet_camera PRIVATE v4l2_camera.cpp camera_texture.cpp)
  target_compile_definitions(facet_camera PUBLIC FACET_CAMERA_HAS_V4L2=1)
endif()
