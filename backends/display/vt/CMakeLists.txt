# facet::vt: the console around a full-screen program (vt_session.h): KD_GRAPHICS,
# the keyboard off, VT switching for a process that owns its VT, all put back
# on close. Linux's VT ioctls only, no library: built wherever Linux is.
add_library(facet_vt vt_session.cpp vt_tty.cpp)
add_library(facet::vt ALIAS facet_vt)
set_target_properties(facet_vt PROPERTIES EXPORT_NAME vt OUTPUT_NAME facet_vt)
facet_target_options(facet_vt)
target_link_libraries(facet_vt PUBLIC facet::runtime)
