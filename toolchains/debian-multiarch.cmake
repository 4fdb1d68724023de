# Shared part of facet's cross toolchain files: Debian's cross compilers for
# FACET_CROSS_TRIPLE, target libraries from Debian multiarch (/usr/lib/<triplet>),
# the target's pkg-config, and qemu-user as the emulator through which ctest (and
# nothing at build time: tests are discovered PRE_TEST) runs target binaries.
# Included by the per-target files, which set FACET_CROSS_TRIPLE,
# FACET_CROSS_PROCESSOR, FACET_CROSS_QEMU, FACET_CROSS_LOADER and FACET_CROSS_FLAGS.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${FACET_CROSS_PROCESSOR})
set(CMAKE_C_COMPILER ${FACET_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FACET_CROSS_TRIPLE}-g++)
set(CMAKE_C_FLAGS_INIT "${FACET_CROSS_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${FACET_CROSS_FLAGS}")

# A board's own sysroot (FACET_SYSROOT, see docs/FIRMWARE.md) replaces multiarch.
set(FACET_SYSROOT "" CACHE PATH "A target root filesystem to build against instead of Debian multiarch")
if(FACET_SYSROOT)
  set(CMAKE_SYSROOT ${FACET_SYSROOT})
  set(CMAKE_FIND_ROOT_PATH ${FACET_SYSROOT})
  set(ENV{PKG_CONFIG_SYSROOT_DIR} ${FACET_SYSROOT})
  set(ENV{PKG_CONFIG_LIBDIR}
      ${FACET_SYSROOT}/usr/lib/${FACET_CROSS_TRIPLE}/pkgconfig:${FACET_SYSROOT}/usr/lib/pkgconfig:${FACET_SYSROOT}/usr/share/pkgconfig)
  set(PKG_CONFIG_EXECUTABLE pkg-config CACHE FILEPATH "")
else()
  set(CMAKE_LIBRARY_ARCHITECTURE ${FACET_CROSS_TRIPLE})
  # Libraries multiarch cannot provide are unpacked by setup-cross.sh under
  # /opt/facet-cross/<triplet> (armel's libpng and zlib, as static archives).
  set(CMAKE_FIND_ROOT_PATH /usr/${FACET_CROSS_TRIPLE} /opt/facet-cross/${FACET_CROSS_TRIPLE})
  # The target's pkg-config looks only in the target's multiarch folders.
  set(PKG_CONFIG_EXECUTABLE ${FACET_CROSS_TRIPLE}-pkg-config CACHE FILEPATH "")
endif()
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# Pitfall (shared/reference/emulation): once Debian's multiarch libc6:<arch> is
# installed, its loader must be used; qemu's -L with the cross sysroot mixes that
# sysroot's ld.so with the multiarch libc.so.6 and threaded code hangs.
if(FACET_SYSROOT)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${FACET_CROSS_QEMU};-L;${FACET_SYSROOT} CACHE STRING "")
elseif(EXISTS "${FACET_CROSS_LOADER}")
  set(CMAKE_CROSSCOMPILING_EMULATOR ${FACET_CROSS_QEMU} CACHE STRING "")
else()
  set(CMAKE_CROSSCOMPILING_EMULATOR ${FACET_CROSS_QEMU};-L;/usr/${FACET_CROSS_TRIPLE} CACHE STRING "")
endif()
