#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, clang++-16, ASan + UBSan) in build/fuzz and runs each for
# a while, starting from the committed seed corpus; prints executions, time and findings per
# harness. New inputs go to build/fuzz/corpus/<family> (not committed: merge the interesting ones
# into fuzz/corpus/<family> by hand); crashes to build/fuzz/findings/<family>/.
#
#   bash scripts/fuzz.sh                      # every harness, 60 s each, one at a time
#   bash scripts/fuzz.sh --time 300 --jobs 2  # 300 s each, two harnesses at once
#   bash scripts/fuzz.sh --only euler,exp_log
#
# Options: --time S (seconds per harness, default 60), --jobs N (harnesses run at once, default 1),
# --only a,b (families), --build-dir DIR (default build/fuzz). CXX overrides the compiler
# (default clang++-16). See docs/fuzzing.md.
set -euo pipefail

cd "$(dirname "$0")/.."
TIME=60
JOBS=1
ONLY=""
BUILD_DIR=build/fuzz
CXX=${CXX:-clang++-16}
while [ $# -gt 0 ]; do
    case "$1" in
        --time) TIME=$2; shift 2 ;;
        --jobs) JOBS=$2; shift 2 ;;
        --only) ONLY=$2; shift 2 ;;
        --build-dir) BUILD_DIR=$2; shift 2 ;;
        -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
        *) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    esac
done

FAMILIES=(matrix decompose euler exp_log quat_interp rotation_between hierarchy scene_graph)
if [ -n "$ONLY" ]; then IFS=, read -r -a FAMILIES <<< "$ONLY"; fi

if ! command -v "$CXX" > /dev/null; then
    echo "fuzz.sh: $CXX not found (apt-get install clang-16 libclang-rt-16-dev)" >&2
    exit 1
fi

TARGETS=()
for f in "${FAMILIES[@]}"; do TARGETS+=("fuzz_$f"); done
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DXFORM_BUILD_FUZZERS=ON -DXFORM_BUILD_TESTS=OFF -DXFORM_BUILD_BENCHMARKS=OFF -DXFORM_BUILD_EXAMPLES=OFF \
      -DXFORM_INSTALL=OFF > "$BUILD_DIR.configure.log" 2>&1 || { cat "$BUILD_DIR.configure.log"; exit 1; }
cmake --build "$BUILD_DIR" -j "${JOBS_BUILD:-2}" --target "${TARGETS[@]}"

run_one() {
    local f=$1
    local corpus="$BUILD_DIR/corpus/$f" findings="$BUILD_DIR/findings/$f" log="$BUILD_DIR/logs/$f.log"
    mkdir -p "$corpus" "$findings" "$BUILD_DIR/logs"
    # -fork=1 keeps fuzzing past a finding (each crash saved under $findings); the committed seeds are
    # read first, new inputs written to $corpus only
    set +e
    "$BUILD_DIR/fuzz/fuzz_$f" "$corpus" "fuzz/corpus/$f" -max_total_time="$TIME" -print_final_stats=1 \
        -artifact_prefix="$findings/" -fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 -timeout=10 \
        > "$log" 2>&1
    set -e
}

pids=()
for f in "${FAMILIES[@]}"; do
    run_one "$f" &
    pids+=($!)
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do sleep 1; done
done
wait

printf '\n%-22s %14s %8s %9s %8s\n' harness executions seconds corpus findings
for f in "${FAMILIES[@]}"; do
    log="$BUILD_DIR/logs/$f.log"
    # fork mode prints "#N ... exec/s: ..." lines; the last one has the total
    execs=$(grep -Eo '^#[0-9]+' "$log" | tail -1 | tr -d '#')
    [ -n "$execs" ] || execs=$(grep -Eo 'number_of_executed_units: [0-9]+' "$log" | awk '{s += $2} END {print s + 0}')
    secs=$(grep -Eo 'time: [0-9]+s' "$log" | tail -1 | grep -Eo '[0-9]+')
    [ -n "$secs" ] || secs=$TIME
    ncorpus=$(find "$BUILD_DIR/corpus/$f" -type f | wc -l)
    nfind=$(find "$BUILD_DIR/findings/$f" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
    printf '%-22s %14s %8s %9s %8s\n' "fuzz_$f" "$execs" "$secs" "$ncorpus" "$nfind"
done
echo
echo "logs: $BUILD_DIR/logs/, findings: $BUILD_DIR/findings/<family>/ (reproduce: $BUILD_DIR/fuzz/fuzz_<family> <file>)"
