# Cross-compiling xform's suite for 64-bit Arm with Debian's cross compiler, the tests run under
# qemu-user (scripts/test-aarch64.sh sets this up). GoogleTest comes from the arm64 multiarch
# package (libgtest-dev:arm64), GLM is header-only and architecture-independent.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)
# Libraries and packages from the target's multiarch directories first; programs from the host.
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
