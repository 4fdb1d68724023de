# 32-bit ARM without an FPU (ARMv5TE/ARMv6 class), soft-float ABI: here float is
# libgcc's emulation, and the fixed-point build is the point.
set(FACET_CROSS_TRIPLE arm-linux-gnueabi)
set(FACET_CROSS_PROCESSOR arm)
set(FACET_CROSS_QEMU qemu-arm)
set(FACET_CROSS_LOADER /lib/ld-linux.so.3)
# -Wno-psabi: as for armhf, GCC's note about a GCC 7.1 ABI change for std::map
# iterators (nlohmann-json's objects), which only matters when mixing with GCC 6.
set(FACET_CROSS_FLAGS "-march=armv5te -mfloat-abi=soft -Wno-psabi")
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
