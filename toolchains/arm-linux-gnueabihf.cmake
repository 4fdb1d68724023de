# 32-bit ARM with a hardware FPU and NEON (Cortex-A7 class), hard-float ABI.
set(FACET_CROSS_TRIPLE arm-linux-gnueabihf)
set(FACET_CROSS_PROCESSOR arm)
set(FACET_CROSS_QEMU qemu-arm)
set(FACET_CROSS_LOADER /lib/ld-linux-armhf.so.3)
# -Wno-psabi: GCC's note that the ABI of some std::pair/vector<double> arguments
# changed in GCC 7.1 concerns mixing with objects built by GCC 6, which never happens.
set(FACET_CROSS_FLAGS "-mcpu=cortex-a7 -mfpu=neon-vfpv4 -mfloat-abi=hard -Wno-psabi")
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
