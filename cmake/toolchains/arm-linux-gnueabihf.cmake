# 32-bit ARM, hard float (ARMv7 boards). Debian: g++-arm-linux-gnueabihf, qemu-user.
set(QF_TRIPLET arm-linux-gnueabihf)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(QF_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake)
