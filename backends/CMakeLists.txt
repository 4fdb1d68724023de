add_subdirectory(null)
add_subdirectory(soft)
add_subdirectory(display)
add_subdirectory(gpio)
add_subdirectory(loop)

# facet_optional_gl(<option> <pkg-config modules> <target name>): ON insists, OFF
# never, AUTO where pkg-config finds the modules. Sets FACET_HAVE_<option>. Also
# used for libdrm's FACET_WITH_DRM and the probe's device libraries, below.
function(facet_optional_gl option modules imported)
  string(TOUPPER "${${option}}" wanted)
  set(found FALSE)
  if(NOT wanted STREQUAL "OFF")
    find_package(PkgConfig)
    if(PkgConfig_FOUND)
      pkg_check_modules(${imported} IMPORTED_TARGET GLOBAL ${modules})
    endif()
    if(${imported}_FOUND)
      set(found TRUE)
    endif()
    if(NOT found AND wanted STREQUAL "ON")
      message(FATAL_ERROR "${option}=ON, but pkg-config finds no ${modules}")
    endif()
    if(NOT found)
      message(STATUS "${option}: pkg-config finds no ${modules}; not built")
    endif()
  endif()
  set(FACET_HAVE_${option} ${found} PARENT_SCOPE)
endfunction()

facet_optional_gl(FACET_WITH_GLES2 "egl;glesv2" FACET_EGL_GLES2)
facet_optional_gl(FACET_WITH_OSMESA "osmesa" FACET_OSMESA)
set(FACET_HAVE_GLES2 ${FACET_HAVE_FACET_WITH_GLES2} CACHE INTERNAL "facet::gles2 is built")
set(FACET_HAVE_OSMESA ${FACET_HAVE_FACET_WITH_OSMESA} CACHE INTERNAL "facet::gles2_osmesa is built")
facet_optional_gl(FACET_WITH_DRM "libdrm" FACET_LIBDRM)
set(FACET_HAVE_DRM ${FACET_HAVE_FACET_WITH_DRM} CACHE INTERNAL "facet::drm_display is built")
if(FACET_HAVE_DRM)
  add_subdirectory(display/drm)
endif()
# facet::window_display (display/window/): the desktop window on SDL2, with
# X11's headers for the connection's fd (the loop polls it). A cross build
# finds them only where its sysroot has them: AUTO leaves it out on ARM.
facet_optional_gl(FACET_WITH_SDL "sdl2;x11" FACET_SDL2)
set(FACET_HAVE_SDL ${FACET_HAVE_FACET_WITH_SDL} CACHE INTERNAL "facet::window_display is built")
if(FACET_HAVE_SDL)
  add_subdirectory(display/window)
endif()
# The fbdev display needs only the kernel's headers: every Linux target, armel too.
if(FACET_WITH_FBDEV AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(FACET_HAVE_FBDEV TRUE CACHE INTERNAL "facet::fbdev_display is built")
  add_subdirectory(display/fbdev)
  add_subdirectory(display/panel)
  add_subdirectory(display/backlight)
else()
  set(FACET_HAVE_FBDEV FALSE CACHE INTERNAL "facet::fbdev_display is built")
endif()
if(FACET_HAVE_GLES2 OR FACET_HAVE_OSMESA)
  add_subdirectory(gles2)
endif()
# facet::gbm_display (display/gbm/): GBM and EGL on the DRM display's card
# selection, so it needs facet::drm_display too.
if(NOT FACET_HAVE_DRM)
  set(FACET_WITH_GBM OFF)
endif()
facet_optional_gl(FACET_WITH_GBM "gbm;egl;libdrm" FACET_GBM_EGL)
set(FACET_HAVE_GBM ${FACET_HAVE_FACET_WITH_GBM} CACHE INTERNAL "facet::gbm_display is built")
if(FACET_HAVE_GBM)
  add_subdirectory(display/gbm)
endif()

# backends/input: facet::input_devices everywhere; facet::evdev_input where
# libevdev is (FACET_WITH_EVDEV; armel's cross setup has none).
facet_optional_gl(FACET_WITH_EVDEV "libevdev" FACET_LIBEVDEV)
set(FACET_HAVE_EVDEV ${FACET_HAVE_FACET_WITH_EVDEV} CACHE INTERNAL "facet::evdev_input is built")
add_subdirectory(input)

# facet_probe (probe/): libdrm, libevdev and libgpiod for the target; armel's
# cross setup installs none of them, so AUTO leaves the probe out there. It
# writes facet::config's DeviceConfig, so it needs FACET_WITH_CONFIG too.
if(NOT FACET_WITH_CONFIG)
  set(FACET_WITH_PROBE OFF)
endif()
facet_optional_gl(FACET_WITH_PROBE "libdrm;libevdev;libgpiod" FACET_PROBE_DEVICES)
set(FACET_HAVE_PROBE ${FACET_HAVE_FACET_WITH_PROBE} CACHE INTERNAL "facet_probe is built")
if(FACET_HAVE_PROBE)
  add_subdirectory(probe)
endif()

# facet::camera (camera/): conversions always; MJPEG with libjpeg (FACET_WITH_JPEG),
# V4L2 capture with the kernel's videodev2.h (FACET_WITH_V4L2). Both are looked
# for whatever the option; facet_auto_outcome says what is built.
function(facet_auto_outcome option found missing have)
  string(TOUPPER "${${option}}" wanted)
  if(NOT found AND wanted STREQUAL "ON")
    message(FATAL_ERROR "${option}=ON, but ${missing}")
  endif()
  if(wanted STREQUAL "OFF")
    set(found FALSE)
  endif()
  set(${have} ${found} CACHE INTERNAL "${option} is built")
endfunction()
# libjpeg through CMake's FindJPEG, not pkg-config: armel's is a static archive
# unpacked outside multiarch (toolchains/setup-cross.sh), as its libpng is.
find_package(JPEG)
# jpeglib.h includes jconfig.h, which Debian keeps under include/<triplet>: the
# compiler looks there for its own target's multiarch root, not armel's unpacked one.
find_path(FACET_JCONFIG_DIR jconfig.h PATHS ${JPEG_INCLUDE_DIRS} PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE}
  NO_DEFAULT_PATH)
facet_auto_outcome(FACET_WITH_JPEG "${JPEG_FOUND}" "CMake finds no libjpeg (libjpeg62-turbo-dev)" FACET_HAVE_JPEG)
include(CheckIncludeFileCXX)
check_include_file_cxx(linux/videodev2.h FACET_VIDEODEV2_H)
facet_auto_outcome(FACET_WITH_V4L2 "${FACET_VIDEODEV2_H}" "there is no linux/videodev2.h (linux-libc-dev)"
  FACET_HAVE_V4L2)
add_subdirectory(camera)
