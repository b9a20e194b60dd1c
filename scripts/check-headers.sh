#!/usr/bin/env bash
# CI tier 3: every public header include/xform/*.hpp compiled on its own (-fsyntax-only, included
# twice to check its guard) with g++ and clang++-16, in C++17 and C++20, with the project's
# warnings as errors (the list in cmake/xformWarnings.cmake); and once more per compiler with
# -fno-exceptions. GLM (for xform/glm.hpp) must be on the default include path (libglm-dev).
#
#   scripts/check-headers.sh
#
# Environment: XFORM_HEADER_COMPILERS (default "g++ clang++-16"), XFORM_HEADER_STDS (default
# "c++17 c++20"), JOBS (default: number of CPUs).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
read -r -a compilers <<<"${XFORM_HEADER_COMPILERS:-g++ clang++-16}"
read -r -a stds <<<"${XFORM_HEADER_STDS:-c++17 c++20}"
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
warnings="-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion -Wdouble-promotion -Werror"

for cxx in "${compilers[@]}"; do
    command -v "$cxx" >/dev/null 2>&1 || { echo "check-headers: compiler $cxx not found" >&2; exit 1; }
done

shopt -s nullglob
headers=("$root"/include/xform/*.hpp)
if [[ ${#headers[@]} -eq 0 ]]; then
    echo "check-headers: no headers in $root/include/xform" >&2
    exit 1
fi

logdir=$(mktemp -d)
trap 'rm -rf "$logdir"' EXIT

# One check per line: compiler, standard, extra flag (or "-"), header name.
checks="$logdir/checks"
: >"$checks"
for h in "${headers[@]}"; do
    name=$(basename "$h")
    for cxx in "${compilers[@]}"; do
        for std in "${stds[@]}"; do
            echo "$cxx $std - $name" >>"$checks"
        done
        echo "$cxx ${stds[0]} -fno-exceptions $name" >>"$checks"
    done
done

check_one() {
    local cxx=$1 std=$2 extra=$3 name=$4
    [[ $extra == - ]] && extra=""
    local log
    log="$XFORM_CHECK_LOGDIR/$(echo "$cxx-$std$extra-$name" | tr '/ ' '__').log"
    # shellcheck disable=SC2086
    if printf '#include <xform/%s>\n#include <xform/%s>\n' "$name" "$name" |
        "$cxx" -std="$std" $XFORM_CHECK_WARNINGS $extra -I"$XFORM_CHECK_ROOT/include" -fsyntax-only -x c++ - \
            >"$log" 2>&1; then
        rm -f "$log"
    else
        echo "FAIL: $cxx -std=$std $extra xform/$name"
        sed 's/^/    /' "$log"
        return 1
    fi
}
export -f check_one
export XFORM_CHECK_LOGDIR=$logdir XFORM_CHECK_WARNINGS=$warnings XFORM_CHECK_ROOT=$root

total=$(wc -l <"$checks")
echo "check-headers: ${#headers[@]} headers x (${compilers[*]}) x (${stds[*]} + -fno-exceptions): $total checks, -j$jobs"
status=0
xargs -P "$jobs" -L 1 bash -c 'check_one "$@"' _ <"$checks" || status=1
failed=$(find "$logdir" -name '*.log' | wc -l)
if [[ $status -ne 0 || $failed -ne 0 ]]; then
    echo "check-headers: $failed of $total checks FAILED"
    exit 1
fi
echo "check-headers: all $total checks passed"
