# 64-bit ARM boards (Cortex-A53/A72 class: Raspberry Pi 3/4/5 and most others).
set(FACET_CROSS_TRIPLE aarch64-linux-gnu)
set(FACET_CROSS_PROCESSOR aarch64)
set(FACET_CROSS_QEMU qemu-aarch64)
set(FACET_CROSS_LOADER /lib/ld-linux-aarch64.so.1)
set(FACET_CROSS_FLAGS "-mcpu=cortex-a53")
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
