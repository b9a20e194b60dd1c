#!/usr/bin/env bash
# Static throughput of the aarch64 kernels, for want of an Arm machine to time them on: compiles
# scripts/mca_aarch64_loops.cpp for aarch64 with aarch64-linux-gnu-g++ (GCC 12) and clang++-16
# --target aarch64-linux-gnu at -O2, cuts out each marked loop body (the scalar path, the kernel,
# or a candidate port the library does not use), and prints llvm-mca's cycles per iteration for
# three cores' models as a markdown table (docs/performance.md, "aarch64").
#
#   scripts/mca-aarch64.sh                      # models: neoverse-n2 cortex-a57 apple-a14
#   XFORM_MCA_CPUS="neoverse-n2" scripts/mca-aarch64.sh
#
# llvm-mca is LLVM 16's (Debian package llvm-16, installed if missing, with the cross compiler).
# Its figures are a model's, not a measurement: they rank code paths, they do not time them.
# neoverse-n2 has its own model in LLVM 16 (also used for neoverse-v1/v2); cortex-a57's model is
# the one LLVM uses for cortex-a76 and neoverse-n1 as well; apple-a14 is the Cyclone model.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
cpus=${XFORM_MCA_CPUS:-neoverse-n2 cortex-a57 apple-a14}
if [[ "${XFORM_SKIP_DEPS:-0}" != 1 ]]; then
    XFORM_DEPS="g++-aarch64-linux-gnu clang-16 llvm-16" bash scripts/install-deps.sh
fi
mca=/usr/lib/llvm-16/bin/llvm-mca
out=build/mca-aarch64
mkdir -p "$out"
flags=(-std=c++17 -O2 -Iinclude -Wall -Wextra -Werror -S)
aarch64-linux-gnu-g++ "${flags[@]}" -o "$out/gcc.s" scripts/mca_aarch64_loops.cpp
clang++-16 --target=aarch64-linux-gnu "${flags[@]}" -mllvm -inline-threshold=2000 -o "$out/clang.s" scripts/mca_aarch64_loops.cpp
python3 - "$mca" "$out" $cpus <<'PY'
import re, subprocess, sys
mca, out, cpus = sys.argv[1], sys.argv[2], sys.argv[3:]
def regions(path):
    r, cur = {}, None
    for ln in open(path):
        m = re.search(r'LLVM-MCA-BEGIN (\w+)', ln)
        if m: cur = m.group(1); r[cur] = []; continue
        if 'LLVM-MCA-END' in ln: cur = None; continue
        s = ln.strip()
        if cur and s and re.match(r'[a-z]', s) and not s.startswith('.'): r[cur].append(s)
    return r
def cycles(body, cpu):
    res = subprocess.run([mca, '-mtriple=aarch64', '-mcpu=' + cpu, '-iterations=100'], input='\n'.join(body),
                         capture_output=True, text=True, check=True).stdout
    return int(re.search(r'Total Cycles:\s+(\d+)', res).group(1)) / 100
comp = {'GCC': regions(out + '/gcc.s'), 'Clang': regions(out + '/clang.s')}
print('llvm-mca cycles per iteration (instructions in the loop body), GCC 12 | Clang 16, -O2:\n')
print('| op | path | ' + ' | '.join(cpus) + ' | instructions |')
print('|---|---|' + '---:|' * (len(cpus) + 1))
for name in comp['GCC']:
    op, path = name.split('__')
    cells = [' / '.join(f'{cycles(comp[c][name], cpu):.1f}' for c in ('GCC', 'Clang')) for cpu in cpus]
    n = ' / '.join(str(len(comp[c][name])) for c in ('GCC', 'Clang'))
    print(f'| {op} | {path} | ' + ' | '.join(cells) + f' | {n} |')
PY
