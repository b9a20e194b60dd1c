#!/usr/bin/env bash
# The conformance suite for 64-bit Arm: cross-compiled with Debian's aarch64-linux-gnu-g++ (GCC
# 12), or with clang++-16 --target aarch64-linux-gnu against that toolchain's headers, and run
# under qemu-user. The level is "neon": the kernels of include/xform/detail/simd_neon.hpp and the
# quaternion product kernel run, and every other function takes the portable scalar path.
# Installs what it lacks: the arm64 architecture in dpkg, g++-aarch64-linux-gnu, qemu-user and
# libgtest-dev:arm64. The whole suite is not part of .ci/run (qemu makes it several times
# slower); CI tier 3 builds and runs test_simd this way with both compilers.
#
#   scripts/test-aarch64.sh            # build/aarch64, GCC, -O2, every ctest case but sweeps/packaging
#   XFORM_AARCH64_CXX=clang scripts/test-aarch64.sh   # the same with Clang 16, build/aarch64-clang
#
# Environment: XFORM_AARCH64_CXX (gcc or clang, default gcc), XFORM_BUILD_DIR (default
# build/aarch64, build/aarch64-clang with clang), XFORM_CXX_FLAGS (default -O2), JOBS,
# XFORM_TARGETS (build only these targets, e.g. "test_simd", with XFORM_CTEST_ARGS="-R ^Simd\."
# selecting their cases: without an -R the cases of the targets not built would run as
# *_NOT_BUILT placeholders and fail, so the script refuses that; default all),
# XFORM_CTEST_EXCLUDE (label regex, default "sweep|packaging|docs|cuda|format"),
# XFORM_CTEST_ARGS (more ctest arguments, e.g. "-E Accuracy": long double is IEEE binary128 in
# software on aarch64, so the accuracy sweeps, which compute their references in it, dominate the
# time under qemu), XFORM_SKIP_DEPS=1. Death tests run in gtest's "fast" style (fork without
# exec: qemu-user without binfmt_misc cannot exec the target binary).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
compiler=${XFORM_AARCH64_CXX:-gcc}
case "$compiler" in
    gcc) toolchain=aarch64-linux-gnu.cmake default_dir=build/aarch64 ;;
    clang) toolchain=aarch64-linux-gnu-clang.cmake default_dir=build/aarch64-clang ;;
    *) echo "test-aarch64: XFORM_AARCH64_CXX must be gcc or clang, not '$compiler'" >&2; exit 2 ;;
esac
build_dir=${XFORM_BUILD_DIR:-$default_dir}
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

echo "== xform aarch64 ($compiler): configure ($flags) in $build_dir"
cmake -S . -B "$build_dir" -G Ninja \
    --toolchain "$root/cmake/toolchains/$toolchain" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-DNDEBUG" \
    -DCMAKE_CXX_STANDARD=17 -DCMAKE_CXX_EXTENSIONS=OFF -DCMAKE_CXX_FLAGS="$flags" \
    -DXFORM_BUILD_BENCHMARKS=OFF -DXFORM_TEST_PACKAGING=OFF -DXFORM_INSTALL=OFF
echo "== xform aarch64: build (-j$jobs)"
targets=()
if [[ -n "${XFORM_TARGETS:-}" ]]; then
    read -r -a names <<<"${XFORM_TARGETS}"
    targets=(--target "${names[@]}")
    if [[ " ${XFORM_CTEST_ARGS:-} " != *" -R "* ]]; then
        echo "test-aarch64: XFORM_TARGETS needs an -R in XFORM_CTEST_ARGS selecting those targets' cases" >&2
        exit 2
    fi
fi
cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
echo "== xform aarch64: ctest under qemu-aarch64 -LE '$exclude'"
cd "$build_dir"
ctest_args=()
if [[ -n "${XFORM_CTEST_ARGS:-}" ]]; then
    read -r -a ctest_args <<<"${XFORM_CTEST_ARGS}"
fi
# --no-tests=error: a selection that matches nothing fails instead of passing vacuously.
GTEST_DEATH_TEST_STYLE=fast ctest --output-on-failure --no-tests=error -j "$jobs" -LE "$exclude" "${ctest_args[@]}"
