#!/usr/bin/env bash
# The conformance suite for 64-bit Arm: cross-compiled with Debian's aarch64-linux-gnu-g++ (GCC
# 12) and run under qemu-user, so the portable scalar path (XFORM_SIMD_LEVEL names the level:
# "neon" on aarch64, where xform has no NEON kernels yet) is proven on a second architecture.
# Installs what it lacks: the arm64 architecture in dpkg, g++-aarch64-linux-gnu, qemu-user and
# libgtest-dev:arm64. Not part of .ci/run (qemu makes the suite several times slower).
#
#   scripts/test-aarch64.sh            # build/aarch64, -O2, every ctest case but sweeps/packaging
#
# Environment: XFORM_BUILD_DIR (default build/aarch64), XFORM_CXX_FLAGS (default -O2), JOBS,
# XFORM_CTEST_EXCLUDE (label regex, default "sweep|packaging|docs|cuda|format"),
# XFORM_CTEST_ARGS (more ctest arguments, e.g. "-E Accuracy": long double is IEEE binary128 in
# software on aarch64, so the accuracy sweeps, which compute their references in it, dominate the
# time under qemu), XFORM_SKIP_DEPS=1. Death tests run in gtest's "fast" style (fork without
# exec: qemu-user without binfmt_misc cannot exec the target binary).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
build_dir=${XFORM_BUILD_DIR:-build/aarch64}
flags=${XFORM_CXX_FLAGS:--O2}
exclude=${XFORM_CTEST_EXCLUDE:-sweep|packaging|docs|cuda|format}

if [[ "${XFORM_SKIP_DEPS:-0}" != 1 ]]; then
    bash scripts/install-deps.sh
    if command -v dpkg >/dev/null 2>&1 && ! dpkg --print-foreign-architectures | grep -qx arm64; then
        sudo=()
        [[ $(id -u) -ne 0 ]] && sudo=(sudo)
        "${sudo[@]}" dpkg --add-architecture arm64
    fi
    XFORM_DEPS="g++-aarch64-linux-gnu qemu-user libgtest-dev:arm64" bash scripts/install-deps.sh
fi

echo "== xform aarch64: configure ($flags) in $build_dir"
cmake -S . -B "$build_dir" -G Ninja \
    --toolchain "$root/cmake/toolchains/aarch64-linux-gnu.cmake" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-DNDEBUG" \
    -DCMAKE_CXX_STANDARD=17 -DCMAKE_CXX_EXTENSIONS=OFF -DCMAKE_CXX_FLAGS="$flags" \
    -DXFORM_BUILD_BENCHMARKS=OFF -DXFORM_TEST_PACKAGING=OFF -DXFORM_INSTALL=OFF
echo "== xform aarch64: build (-j$jobs)"
cmake --build "$build_dir" -j "$jobs"
echo "== xform aarch64: ctest under qemu-aarch64 -LE '$exclude'"
cd "$build_dir"
ctest_args=()
if [[ -n "${XFORM_CTEST_ARGS:-}" ]]; then
    read -r -a ctest_args <<<"${XFORM_CTEST_ARGS}"
fi
GTEST_DEATH_TEST_STYLE=fast ctest --output-on-failure -j "$jobs" -LE "$exclude" "${ctest_args[@]}"
