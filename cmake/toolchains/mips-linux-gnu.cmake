# MIPS32 big-endian: the byte-order check of the message encoding. Debian: g++-mips-linux-gnu.
set(QF_TRIPLET mips-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR mips)
set(QF_QEMU qemu-mips)
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake)
