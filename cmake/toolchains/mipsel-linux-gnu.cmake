# MIPS32 little-endian (the ERS-7's MIPS R7000 family). Debian: g++-mipsel-linux-gnu, qemu-user.
set(QF_TRIPLET mipsel-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR mipsel)
set(QF_QEMU qemu-mipsel)
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake)
