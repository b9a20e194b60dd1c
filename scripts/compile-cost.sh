#!/usr/bin/env bash
# Compile cost of xform's public headers beside GLM's: for each header, a translation unit that
# includes only it, compiled twice, -fsyntax-only (parsing) and -c -O2 (what an empty user file
# pays), each the median of N runs, in milliseconds. Prints a markdown table (docs/compile-cost.md
# holds the last one). Needs the compiler and libglm-dev (scripts/install-deps.sh installs both).
#
#   scripts/compile-cost.sh              # g++, C++17, 5 runs each
#   CXX=clang++-16 RUNS=3 scripts/compile-cost.sh
#
# The machine should be idle: the figures are wall-clock times of one compiler process.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cxx=${CXX:-g++}
runs=${RUNS:-5}
std=${XFORM_STD:-c++17}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now_ms() { echo $(($(date +%s%N) / 1000000)); }

# median_ms <flags...>: the median wall time of compiling $tmp/tu.cpp with the flags, in ms.
median_ms() {
    local times=() t0 t1
    for ((k = 0; k < runs; ++k)); do
        t0=$(now_ms)
        "$cxx" -std="$std" -DGLM_ENABLE_EXPERIMENTAL -I"$root/include" "$@" "$tmp/tu.cpp" -o "$tmp/tu.o"
        t1=$(now_ms)
        times+=($((t1 - t0)))
    done
    printf '%s\n' "${times[@]}" | sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'
}

# row <label> <include lines...>
row() {
    local label=$1
    shift
    : >"$tmp/tu.cpp"
    for inc in "$@"; do echo "#include <$inc>" >>"$tmp/tu.cpp"; done
    echo 'int main() { return 0; }' >>"$tmp/tu.cpp"
    local syn obj
    syn=$(median_ms -fsyntax-only)
    obj=$(median_ms -c -O2)
    printf '| %s | %s | %s |\n' "$label" "$syn" "$obj"
}

echo "Compile cost, $($cxx --version | head -n 1), -std=$std, median of $runs runs, ms"
echo "($(nproc) CPUs, load average $(cut -d ' ' -f 1 /proc/loadavg) at the start, $(date -u +%Y-%m-%dT%H:%MZ))"
echo
echo "| translation unit including | -fsyntax-only | -c -O2 |"
echo "|---|---:|---:|"
row "(nothing: an empty main)"
row "\`<cmath>\` (what every xform header with math pulls in)" cmath
for h in "$root"/include/xform/*.hpp; do
    name=$(basename "$h")
    row "\`xform/$name\`" "xform/$name"
done
row "\`glm/glm.hpp\`" glm/glm.hpp
row "GLM for the same ground: \`glm.hpp\`, \`gtc/quaternion.hpp\`, \`gtc/matrix_transform.hpp\`, \`gtx/euler_angles.hpp\`, \`gtx/dual_quaternion.hpp\`" \
    glm/glm.hpp glm/gtc/quaternion.hpp glm/gtc/matrix_transform.hpp glm/gtx/euler_angles.hpp glm/gtx/dual_quaternion.hpp
