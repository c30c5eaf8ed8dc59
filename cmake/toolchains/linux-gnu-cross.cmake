# Shared part of the cross toolchain files: Debian's g++-<triplet> cross compiler, its
# libraries under /usr/<triplet>, and qemu-user as the emulator through which ctest runs
# the target's test programs (CMAKE_CROSSCOMPILING_EMULATOR). Set QF_TRIPLET,
# CMAKE_SYSTEM_PROCESSOR and QF_QEMU before including this file.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${QF_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${QF_TRIPLET}-g++)
set(CMAKE_FIND_ROOT_PATH /usr/${QF_TRIPLET})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# -L: the target's dynamic loader and libc come from the cross toolchain's directory.
set(CMAKE_CROSSCOMPILING_EMULATOR ${QF_QEMU} -L /usr/${QF_TRIPLET})
# Eigen is headers only and the same for every target: use the host's package.
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen's CMake package (headers only)")
