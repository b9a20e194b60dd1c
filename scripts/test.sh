#!/usr/bin/env bash
# The README's test command: installs the Debian packages it lacks, then configures, builds and
# runs the whole ctest suite except the long sweeps (label `sweep`), with GCC at
# -O2 -march=x86-64-v3 (FMA contraction on, as users build it).
#
#   scripts/test.sh
#
# Environment (all optional):
#   CXX               compiler (default g++)
#   XFORM_BUILD_DIR   build directory (default build/test)
#   XFORM_CXX_FLAGS   compile flags (default "-O2 -march=x86-64-v3", without -march on a CPU
#                     or architecture that lacks x86-64-v3)
#   XFORM_CMAKE_ARGS  extra arguments for the configure step
#   XFORM_CTEST_EXCLUDE  ctest label regex to exclude (default "sweep")
#   JOBS              parallel build and test jobs (default: number of CPUs)
#   XFORM_SKIP_DEPS=1 do not run scripts/install-deps.sh
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

if [[ "${XFORM_SKIP_DEPS:-0}" != 1 ]]; then
    bash "$root/scripts/install-deps.sh"
fi

jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
build_dir=${XFORM_BUILD_DIR:-build/test}
cxx=${CXX:-g++}
exclude=${XFORM_CTEST_EXCLUDE:-sweep}

if [[ -z "${XFORM_CXX_FLAGS+set}" ]]; then
    XFORM_CXX_FLAGS="-O2 -march=x86-64-v3"
    # -march=x86-64-v3 binaries die with SIGILL on a CPU without AVX2/FMA/BMI2: fall back.
    ldso=/lib64/ld-linux-x86-64.so.2
    if [[ $(uname -m) != x86_64 ]]; then
        XFORM_CXX_FLAGS="-O2"
    elif [[ -x $ldso ]] && ! "$ldso" --help 2>/dev/null | grep -q 'x86-64-v3 (supported'; then
        echo "test.sh: this CPU does not support x86-64-v3; building with -O2 only" >&2
        XFORM_CXX_FLAGS="-O2"
    fi
fi

extra_args=()
if [[ -n "${XFORM_CMAKE_ARGS:-}" ]]; then
    read -r -a extra_args <<<"${XFORM_CMAKE_ARGS}"
fi

echo "== xform: configure ($cxx, $XFORM_CXX_FLAGS) in $build_dir"
# CMAKE_CXX_FLAGS_RELEASE without -O3, so that the optimization level is the one above.
cmake -S . -B "$build_dir" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_CXX_STANDARD=17 -DCMAKE_CXX_EXTENSIONS=OFF \
    -DCMAKE_CXX_FLAGS="$XFORM_CXX_FLAGS" \
    -DCMAKE_CXX_FLAGS_RELEASE="-DNDEBUG" \
    "${extra_args[@]}"

echo "== xform: build (-j$jobs)"
cmake --build "$build_dir" -j "$jobs"

echo "== xform: ctest -LE '$exclude'"
cd "$build_dir"
ctest --output-on-failure -j "$jobs" -LE "$exclude"
