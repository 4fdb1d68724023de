# facet's programs: the demo-scene library (facet_demo), facet-render,
# facet-bench, facet-info, facet-probe (where facet_probe is built) and an
# example of embedding facet in a device application.
add_subdirectory(common)
add_subdirectory(facet-bench)
add_subdirectory(facet-info)
if(TARGET facet_probe)
  add_subdirectory(facet-probe)
endif()
# The others write PNG files.
if(FACET_WITH_PNG)
  add_subdirectory(facet-render)
  add_subdirectory(examples/embed-rgb565)
  if(FACET_HAVE_V4L2)
    add_subdirectory(examples/camera-room)
  endif()
endif()
