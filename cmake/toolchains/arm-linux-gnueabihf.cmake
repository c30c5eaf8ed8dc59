# 32-bit ARM, hard float (ARMv7 boards). Debian: g++-arm-linux-gnueabihf, qemu-user.
set(QF_TRIPLET arm-linux-gnueabihf)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(QF_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake)
# GCC notes that the ABI for passing some aggregates changed in GCC 7.1: informational only
# (every object here is built by one compiler), and noise in the build log.
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")
