# 32-bit ARM with a hardware FPU and NEON (Cortex-A7 class), hard-float ABI.
set(FACET_CROSS_TRIPLE arm-linux-gnueabihf)
set(FACET_CROSS_PROCESSOR arm)
set(FACET_CROSS_QEMU qemu-arm)
set(FACET_CROSS_LOADER /lib/ld-linux-armhf.so.3)
set(FACET_CROSS_FLAGS "-mcpu=cortex-a7 -mfpu=neon-vfpv4 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
