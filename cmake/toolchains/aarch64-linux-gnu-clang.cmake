# Cross-compiling xform's suite for 64-bit Arm with Clang 16 (clang++-16 --target), against the
# headers and libraries of Debian's aarch64 GCC cross toolchain (g++-aarch64-linux-gnu); the tests
# run under qemu-user as with aarch64-linux-gnu.cmake. XFORM_AARCH64_CXX=clang
# scripts/test-aarch64.sh uses it.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_CXX_COMPILER clang++-16)
set(CMAKE_CXX_COMPILER_TARGET aarch64-linux-gnu)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
