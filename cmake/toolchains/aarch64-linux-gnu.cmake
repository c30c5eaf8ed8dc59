# 64-bit ARM (current small robots' boards). Debian: g++-aarch64-linux-gnu, qemu-user.
set(QF_TRIPLET aarch64-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(QF_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake)
