#!/usr/bin/env bash
# The README's bench command: builds and runs the benchmark comparison of xform against GLM
# (plain and SIMD) and the demo example, then prints the table.
#
#   scripts/bench.sh                      # GCC, -O2 -march=native, into build/bench
#   scripts/bench.sh --cxx clang++-16     # Clang 16, into build/bench-clang++-16
#
# On a fresh Debian 12 machine it first installs what it lacks (cmake ninja-build g++ libglm-dev
# libbenchmark-dev python3 binutils, and clang-16 for --cxx clang++-16), as root or through sudo.
# Output: the table on stdout and in <build dir>/bench_table.md; the raw results (Google Benchmark
# JSON, one file per op and implementation) and console logs in <build dir>/results/.
# A full run (133 ops, 38 of them xform only) takes about 7 minutes on two cores when the
# binaries are built: about 3 for the 68 ops of the core, rotation, transforms, Euler, Lie and
# interpolation sources, 2 to 2.5 for the 39 hierarchy and scene-graph ops (fixed pass counts;
# building their 1M-node fixtures takes most of it), under 2 for the 26 batch ops. A rebuild
# adds about a minute.
#
# Options:
#   --cxx COMPILER      C++ compiler (default: c++, i.e. GCC 12 on Debian 12)
#   --build-dir DIR     build directory (default: build/bench, or build/bench-COMPILER with --cxx)
#   --flags "FLAGS"     optimization/target flags of every benchmark binary (default: -O2 -march=native)
#   --reps N            repetitions per benchmark; the table quotes medians (default: 5)
#   --min-time S        minimum timed seconds per repetition (default: 0.1)
#   --filter REGEX      run only the benchmarks matching REGEX (Google Benchmark syntax)
#   --buffer-offset N   start the timed loops' buffers N bytes past a 64-byte boundary (0, 16, 32,
#                       48; default 0, cache-line aligned; 16-48 are what malloc may return)
#   --quick             --reps 3 --min-time 0.02, and at most 2 passes per repetition for the
#                       hierarchy and scene-graph ops (which run fixed pass counts): a fast smoke
#                       run (numbers are rougher)
#   -h, --help          this text
set -euo pipefail

cd "$(dirname "$0")/.."
ROOT=$(pwd)

CXX_BIN=""
BUILD_DIR=""
FLAGS="-O2 -march=native"
REPS=5
MIN_TIME=0.1
FILTER=""
BUFFER_OFFSET=0
MAX_PASSES=""

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; }

while [ $# -gt 0 ]; do
    case "$1" in
        --cxx) CXX_BIN=$2; shift 2 ;;
        --build-dir) BUILD_DIR=$2; shift 2 ;;
        --flags) FLAGS=$2; shift 2 ;;
        --reps) REPS=$2; shift 2 ;;
        --min-time) MIN_TIME=$2; shift 2 ;;
        --filter) FILTER=$2; shift 2 ;;
        --buffer-offset) BUFFER_OFFSET=$2; shift 2 ;;
        --quick) REPS=3; MIN_TIME=0.02; MAX_PASSES=2; shift ;;
        -h|--help) usage; exit 0 ;;
        *) echo "bench.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    esac
done

if [ -z "$BUILD_DIR" ]; then
    if [ -n "$CXX_BIN" ]; then BUILD_DIR="build/bench-$(basename "$CXX_BIN")"; else BUILD_DIR="build/bench"; fi
fi

# ---- Debian packages ---------------------------------------------------------------------------
PACKAGES="cmake ninja-build g++ libglm-dev libbenchmark-dev python3 binutils"
case "$CXX_BIN" in
    clang++-16|*/clang++-16) PACKAGES="$PACKAGES clang-16" ;;
esac
missing=""
for p in $PACKAGES; do
    dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
    echo "== installing:$missing"
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
            echo "bench.sh: need root (or sudo) to install:$missing" >&2; exit 1
        fi
    fi
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
    # shellcheck disable=SC2086
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
fi

# ---- configure and build -------------------------------------------------------------------------
CMAKE_ARGS=(-S . -B "$BUILD_DIR" -G Ninja
    -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_FLAGS_RELEASE=-DNDEBUG
    "-DXFORM_BENCH_OPT_FLAGS=$FLAGS"
    -DXFORM_BUILD_BENCHMARKS=ON -DXFORM_BUILD_EXAMPLES=ON
    -DXFORM_BUILD_TESTS=OFF -DXFORM_INSTALL=OFF)
if [ -n "$CXX_BIN" ]; then CMAKE_ARGS+=("-DCMAKE_CXX_COMPILER=$CXX_BIN"); fi

echo "== configuring $BUILD_DIR"
mkdir -p "$BUILD_DIR"
cmake "${CMAKE_ARGS[@]}" >"$BUILD_DIR/configure.log" 2>&1 || { cat "$BUILD_DIR/configure.log"; exit 1; }
echo "== building bench_xform bench_glm bench_glm_simd example_demo"
cmake --build "$BUILD_DIR" --target bench_xform bench_glm bench_glm_simd example_demo

# ---- demo ----------------------------------------------------------------------------------------
echo "== demo (examples/demo.cpp)"
"$BUILD_DIR/examples/example_demo"

# ---- benchmarks ----------------------------------------------------------------------------------
ARGS=("--benchmark_repetitions=$REPS" --benchmark_report_aggregates_only=true
      "--benchmark_min_time=$MIN_TIME" --benchmark_min_warmup_time=0.01 "--buffer_offset=$BUFFER_OFFSET")
if [ -n "$MAX_PASSES" ]; then ARGS+=("--max_passes=$MAX_PASSES"); fi

# Interleaved: for each op, the three binaries run back to back (in a rotating order), so that a
# change of load on a shared machine hits the implementations of an op alike.
RESULTS="$BUILD_DIR/results"
rm -rf "$RESULTS"
mkdir -p "$RESULTS"
OPS=$("$BUILD_DIR/bench/bench_xform" --benchmark_list_tests ${FILTER:+"--benchmark_filter=$FILTER"} | sed 's#/.*##' | awk '!seen[$0]++')
IMPLS=(xform glm glm_simd)
echo "== running $(echo "$OPS" | wc -l) ops x 3 implementations, ${REPS} x ${MIN_TIME} s each (console output in $RESULTS/*.log)"
i=0
for op in $OPS; do
    for j in 0 1 2; do
        impl=${IMPLS[$(( (i + j) % 3 ))]}
        # an op only xform has (GLM has no equivalent) is not in the GLM binaries
        [ -n "$("$BUILD_DIR/bench/bench_$impl" --benchmark_list_tests "--benchmark_filter=^$op/" 2>/dev/null)" ] || continue
        "$BUILD_DIR/bench/bench_$impl" "${ARGS[@]}" "--benchmark_filter=^$op/" \
            "--benchmark_out=$RESULTS/$(printf %02d "$i").${op}.${impl}.json" --benchmark_out_format=json >>"$RESULTS/bench_$impl.log" 2>&1 \
            || { cat "$RESULTS/bench_$impl.log"; exit 1; }
    done
    printf '   %s\n' "$op"
    i=$((i + 1))
done
echo
title="xform vs GLM ($(basename "${CXX_BIN:-c++}"), ${FLAGS}$([ "$BUFFER_OFFSET" = 0 ] || echo ", buffers at +$BUFFER_OFFSET bytes"))"
python3 scripts/bench_table.py "$RESULTS" --calls --title "$title" --out "$BUILD_DIR/bench_table.md"
echo
echo "(table written to $BUILD_DIR/bench_table.md)"
