#!/usr/bin/env python3
"""Pair xform's benchmarks with GLM's and print a markdown table (python3, stdlib only).

Reads the Google Benchmark JSON of bench_xform, bench_glm and bench_glm_simd (files given on the
command line), or runs the binaries itself (--run BIN...), pairs benchmarks named
`<op>/<impl>` (impl: xform, glm, glm_simd; Google Benchmark's own suffixes such as
`/manual_time`, `/iterations:N` and `_median` are ignored), and prints:

    | op | xform ns | glm ns | glm_simd ns | xform / best GLM |

with medians over repetitions of the time per item (ns), the CPU, compiler and flags of the
binaries, and notes: ops whose output checksums disagree between implementations (relative
tolerance --tolerance, or the op's own counter chk_tol where larger), and ops whose timed loop
was interrupted often. When some op reports the counter `recomputed` (the hierarchy and
scene-graph ops: the fraction of the outputs recomputed per pass) the table has a column for it;
when some op reports bytes_per_second (the large batch ops and their copy floors) it has a GB/s
column per implementation.
Ops labelled "xform only" (GLM has no equivalent) have no GLM results; ops named `<op>_d` are
the double precision variants of `<op>`. With --calls it also disassembles the binaries
(objdump) and reports how each timed loop was compiled: the widest vector registers it uses and
the functions it still calls out of line (an op GCC did not inline); for the hierarchy and
scene-graph passes, which call into the library, the library functions they reach are followed.

Examples:
    scripts/bench_table.py build/bench/bench_xform.json build/bench/bench_glm.json \\
        build/bench/bench_glm_simd.json --calls --out build/bench/bench_table.md
    scripts/bench_table.py --run build/bench/bench/bench_xform build/bench/bench/bench_glm \\
        build/bench/bench/bench_glm_simd -- --benchmark_repetitions=5
"""

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

IMPLS = ("xform", "glm", "glm_simd")
GLM_IMPLS = ("glm", "glm_simd")
XFORM_ONLY = "xform only"  # the label of the ops only bench_xform registers (bench_common.hpp)
# Google Benchmark's own name components after <op>/<impl>: the timing, and settings fixed at
# registration (the hierarchy and scene-graph ops run a fixed number of passes: /iterations:N).
SUFFIX_RE = re.compile(r"/(manual_time|real_time|process_time|iterations:\d+|repeats:\d+|min_time:[0-9.e+-]+s?"
                       r"|min_warmup_time:[0-9.e+-]+s?|threads:\d+)$")


def split_name(run_name):
    """'mat4_mul/xform/manual_time' -> ('mat4_mul', 'xform'); None if not <op>/<impl>."""
    name = run_name
    while True:
        stripped = SUFFIX_RE.sub("", name)
        if stripped == name:
            break
        name = stripped
    if "/" not in name:
        return None
    op, impl = name.rsplit("/", 1)
    if impl not in IMPLS:
        return None
    return op, impl


def ns_per_item(entry):
    if "per_item" in entry:
        return entry["per_item"] * 1e9
    if entry.get("items_per_second"):
        return 1e9 / entry["items_per_second"]
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[entry.get("time_unit", "ns")]
    return entry["real_time"] * scale / 1024.0


class Result:
    def __init__(self):
        self.ns = None          # median ns per item
        self.reps = 0
        self.checksum = None
        self.chk_scale = None
        self.interrupted = 0.0
        self.cv = None          # coefficient of variation over the repetitions
        self.error = None
        self.label = ""
        self.chk_tol = None     # the op's own checksum tolerance (counter chk_tol), if it sets one
        self.recomputed = None  # counter `recomputed` (hierarchy and scene-graph ops)
        self.gbps = None        # bytes_per_second / 1e9 (the large batch ops and their floors)


def load(doc):
    """Results {(op, impl): Result} and the context of one JSON document."""
    per_run = {}
    medians = {}
    cvs = {}
    errors = {}
    for b in doc.get("benchmarks", []):
        key = split_name(b.get("run_name", b.get("name", "")))
        if key is None:
            continue
        if b.get("error_occurred"):
            errors[key] = b.get("error_message", "error")
            continue
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[key] = b
            elif b.get("aggregate_name") == "cv":
                cvs[key] = b.get("real_time")
        else:
            per_run.setdefault(key, []).append(b)
    results = {}
    for key in set(per_run) | set(medians) | set(errors):
        r = Result()
        if key in errors:
            r.error = errors[key]
        runs = per_run.get(key, [])
        if runs:
            r.ns = statistics.median(ns_per_item(b) for b in runs)
            r.reps = len(runs)
            src = runs[0]
            r.interrupted = max(b.get("interrupted", 0.0) for b in runs)
            if len(runs) > 1:
                t = [ns_per_item(b) for b in runs]
                r.cv = statistics.stdev(t) / statistics.mean(t)
        if key in medians:
            m = medians[key]
            r.ns = ns_per_item(m)  # median of the repetitions' times
            r.reps = max(r.reps, int(m.get("repetitions", 1)))
            r.interrupted = max(r.interrupted, m.get("interrupted", 0.0))
            src = m
        if key in cvs and cvs[key] is not None:
            r.cv = cvs[key]
        if runs or key in medians:
            r.checksum = src.get("checksum")
            r.chk_scale = src.get("chk_scale")
            r.label = src.get("label", "")
            r.chk_tol = src.get("chk_tol")
            r.recomputed = src.get("recomputed")
            if src.get("bytes_per_second"):
                r.gbps = src["bytes_per_second"] / 1e9
        results[key] = r
    return results, doc.get("context", {})


def run_binaries(binaries, extra):
    docs = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, exe in enumerate(binaries):
            out = os.path.join(tmp, "out%d.json" % i)
            cmd = [exe, "--benchmark_out=" + out, "--benchmark_out_format=json"] + extra
            print("running:", " ".join(cmd), file=sys.stderr)
            subprocess.run(cmd, check=True, stdout=sys.stderr)
            with open(out) as f:
                docs.append(json.load(f))
    return docs


# ---- how the timed loops are compiled (objdump) ------------------------------------------------

FUNC_RE = re.compile(r"^[0-9a-f]+ <(.*)>:$")
OP_RE = re.compile(r"bench::ops::(\w+)")
KERNEL_RE = re.compile(r"bench::(map1|map2|map_fixed|chain|hier_pass|scene_pass|batch_pass|batch_copy_pass)<")
# The hierarchy, scene-graph and batch passes call into the library (update_worlds, traverse,
# transform_points...): for them the library functions reached out of line are followed too.
PASS_RE = re.compile(r"bench::(hier_pass|scene_pass|batch_pass|batch_copy_pass)<")
TARGET_RE = re.compile(r"\s(call|jmp)\s+[0-9a-f]+ <(.*)>$")
LIBM = ("sqrtf", "sinf", "cosf", "sincosf", "acosf", "asinf", "atan2f", "atanf", "tanf", "expf", "logf", "sqrt",
        "sin", "cos", "sincos", "acos", "asin", "atan2", "hypotf", "hypot",
        "powf", "exp", "log", "pow")


def short_callee(text):
    m = re.search(r"<(.*)>", text)
    name = m.group(1) if m else text.strip()
    name = name.replace("@plt", "")
    name = re.sub(r" \[clone [^\]]*\]", "", name)
    if name in LIBM:
        return "libm:" + name
    name = re.sub(r"xform::v\d+_\d+_\w+?::", "xform::", name)
    name = re.sub(r"\(glm::qualifier\)\d", "Q", name)
    # drop the argument list and the return type: keep the qualified name, template args included
    depth, cut, last_space = 0, len(name), -1
    for i, ch in enumerate(name):
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth -= 1
        elif ch == "(" and depth == 0 and not name[:i].endswith("operator"):
            cut = i
            break
        elif ch == " " and depth == 0:
            last_space = i
    return name[last_space + 1:cut][:70]


ARITH_RE = re.compile(r"\s(v?(?:fn?m(?:add|sub)\w*|mul|add|sub|div|sqrt|min|max|rsqrt|rcp)(p[sd]|s[sd]))\s+(.*)$")
WIDTH_RANK = {"scalar": 0, "xmm": 1, "ymm": 2, "zmm": 3}


def base_name(name):
    return re.sub(r" \[clone [^\]]*\]", "", name)


def follow(name):
    """Whether a pass kernel's callee is library code whose own calls are followed."""
    return "@plt" not in name and ("xform::" in name or "glm::" in name or "bench::impl::" in name)


def disassemble(exe):
    """{op: (vector width, [out-of-line callees])} for the timed loops of one binary."""
    objdump = shutil.which("objdump")
    if not objdump or not os.path.exists(exe):
        return None
    text = subprocess.run([objdump, "-d", "-C", "--no-show-raw-insn", exe], check=True, capture_output=True,
                          text=True).stdout
    # Every function: its widest packed float arithmetic, the functions it calls, and the other
    # functions it jumps to (tail calls), in order of appearance.
    funcs = {}
    order = []
    cur = None
    for line in text.splitlines():
        m = FUNC_RE.match(line)
        if m:
            name = m.group(1)
            cur = {"width": "scalar", "calls": [], "jumps": []}
            funcs[name] = cur
            order.append(name)
            cur_base = base_name(name)
            continue
        if cur is None:
            continue
        if not line.strip():
            cur = None
            continue
        a = ARITH_RE.search(line)
        if a:
            if a.group(2).startswith("p"):
                reg = "zmm" if "%zmm" in a.group(3) else ("ymm" if "%ymm" in a.group(3) else "xmm")
                if WIDTH_RANK[reg] > WIDTH_RANK[cur["width"]]:
                    cur["width"] = reg
        t = TARGET_RE.search(line)
        if t:
            target = t.group(2)
            if t.group(1) == "call":
                if target not in cur["calls"]:
                    cur["calls"].append(target)
            elif not re.search(r"\+0x[0-9a-f]+$", target) and base_name(target) != cur_base:
                if target not in cur["jumps"]:
                    cur["jumps"].append(target)
        elif re.search(r"\scall\s", line):
            target = "raw:" + line.split("call", 1)[1]  # an indirect call
            if target not in cur["calls"]:
                cur["calls"].append(target)
    out = {}
    for name in order:
        if not KERNEL_RE.search(name):
            continue
        op = OP_RE.search(name)
        if not op:
            continue
        info = funcs[name]
        width = info["width"]
        if PASS_RE.search(name):
            # Breadth first through the library functions the pass reaches out of line.
            reached, queue, seen = [], list(info["calls"] + info["jumps"]), {name}
            depth = {c: 1 for c in queue}
            while queue:
                callee = queue.pop(0)
                if callee in seen:
                    continue
                seen.add(callee)
                reached.append(callee)
                sub = funcs.get(callee)
                if sub is None or not follow(callee) or depth[callee] >= 6:
                    continue
                if WIDTH_RANK[sub["width"]] > WIDTH_RANK[width]:
                    width = sub["width"]
                for c in sub["calls"] + sub["jumps"]:
                    if c not in seen and c not in depth:
                        depth[c] = depth[callee] + 1
                        queue.append(c)
        else:
            reached = info["calls"]
        calls = []
        for callee in reached:
            short = short_callee(callee[4:] if callee.startswith("raw:") else "<%s>" % callee)
            if short in ("__clang_call_terminate", "std::terminate"):
                continue  # a noexcept landing pad, never taken
            if short not in calls:
                calls.append(short)
        out[op.group(1)] = (("packed " + width) if width != "scalar" else "scalar", calls)
    return out


# ---- table ----------------------------------------------------------------------------------------

def fmt_ns(r):
    if r is None:
        return "-"
    if r.error:
        return "error"
    if r.ns is None:
        return "-"
    return "%.3g" % r.ns if r.ns < 10 else "%.1f" % r.ns


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("json", nargs="*", help="Google Benchmark JSON files, or directories of them")
    ap.add_argument("--run", nargs="+", metavar="BIN", help="run these benchmark binaries (args after --)")
    ap.add_argument("--calls", action="store_true", help="disassemble the binaries: how each timed loop is compiled")
    ap.add_argument("--out", help="also write the markdown to this file")
    ap.add_argument("--title", default="xform vs GLM", help="heading of the table")
    ap.add_argument("--tolerance", type=float, default=1e-4, help="relative checksum tolerance (default 1e-4)")
    ap.add_argument("--check", action="store_true",
                    help="exit with status 1 if a benchmark failed, an op lacks an implementation, or checksums disagree")
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:  # arguments for the benchmark binaries (with --run)
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    args = ap.parse_args(argv)

    docs = []
    paths = []
    for path in args.json:
        if os.path.isdir(path):
            paths += sorted(os.path.join(path, n) for n in os.listdir(path) if n.endswith(".json"))
        else:
            paths.append(path)
    for path in paths:
        with open(path) as f:
            docs.append(json.load(f))
    if args.run:
        docs += run_binaries(args.run, extra)
    if not docs:
        ap.error("no input: give JSON files or --run BIN...")

    results = {}
    contexts = {}
    loads = {}
    for doc in docs:
        res, ctx = load(doc)
        results.update(res)
        impl = ctx.get("impl") or (next(iter(res))[1] if res else "?")
        contexts.setdefault(impl, ctx)
        if ctx.get("load_avg"):
            loads.setdefault(impl, []).append(ctx["load_avg"][0])

    ops = []
    for (op, _impl) in results:
        if op not in ops:
            ops.append(op)
    # keep the binaries' registration order (from the xform binary's run when there is one)
    order = []
    xdocs = [d for d in docs if d.get("context", {}).get("impl") == "xform"]
    for doc in xdocs + docs:
        for b in doc.get("benchmarks", []):
            key = split_name(b.get("run_name", b.get("name", "")))
            if key and key[0] not in order:
                order.append(key[0])
    ops = order + [o for o in ops if o not in order]

    lines = []
    lines.append("### %s" % args.title)
    lines.append("")
    lines.append("Median time per item, ns (lower is better); ratio < 1: xform is faster than the best GLM.")
    lines.append("")
    # The hierarchy and scene-graph ops report the fraction of the outputs recomputed per pass.
    with_recomputed = any(r.recomputed is not None for r in results.values())
    # The large batch ops and their floors report bytes_per_second: GB/s (10^9 bytes) per implementation.
    with_gbps = any(r.gbps is not None for r in results.values())
    header = "| op | xform ns | glm ns | glm_simd ns | xform / best GLM |"
    if with_recomputed:
        header += " recomputed |"
    if with_gbps:
        header += " xform GB/s | glm GB/s | glm_simd GB/s |"
    lines.append(header)
    lines.append("|---|" + "---:|" * (header.count("|") - 2))
    notes = []
    failures = []
    xform_only = []
    for op in ops:
        row = {impl: results.get((op, impl)) for impl in IMPLS}
        ratio = "-"
        x = row["xform"]
        best = [row[i].ns for i in GLM_IMPLS if row[i] is not None and row[i].ns is not None and not row[i].error]
        if x is not None and x.ns is not None and not x.error and best:
            ratio = "%.2f" % (x.ns / min(best))
        label = op + (" (latency)" if op.endswith("_latency") else " (double)" if op.endswith("_d") else "")
        only = x is not None and x.label == XFORM_ONLY
        if only:
            xform_only.append(op)
        cells = [label, fmt_ns(row["xform"]), fmt_ns(row["glm"]), fmt_ns(row["glm_simd"]), ratio]
        if with_recomputed:
            rec = [row[i].recomputed for i in IMPLS if row[i] is not None and row[i].recomputed is not None]
            cells.append("%.3g" % rec[0] if rec else "-")
        if with_gbps:
            cells += ["%.3g" % row[i].gbps if row[i] is not None and row[i].gbps is not None and not row[i].error
                      else "-" for i in IMPLS]
        lines.append("| " + " | ".join(cells) + " |")
        # checks
        have = [(i, row[i]) for i in IMPLS if row[i] is not None and row[i].checksum is not None]
        if len(have) > 1:
            ref_impl, ref = have[0]
            for impl, r in have[1:]:
                scale = max(abs(ref.chk_scale or 0), abs(r.chk_scale or 0), 1e-30)
                # an op may widen the tolerance for itself (counter chk_tol: float hierarchies
                # 30000 levels deep, where rounding differences compound)
                tolerance = max(args.tolerance, ref.chk_tol or 0, r.chk_tol or 0)
                if abs(r.checksum - ref.checksum) > tolerance * scale:
                    failures.append(op)
                    notes.append("- %s: output checksum of %s (%.6g) differs from %s's (%.6g): the results disagree"
                                 % (op, impl, r.checksum, ref_impl, ref.checksum))
        for impl in IMPLS:
            r = row[impl]
            if r is None and only and impl in GLM_IMPLS:
                continue  # GLM has no equivalent: no GLM binary registers the op
            if r is None:
                failures.append(op)
                notes.append("- %s/%s: missing" % (op, impl))
            elif r.error:
                failures.append(op)
                notes.append("- %s/%s: %s" % (op, impl, r.error))
            if r is not None and r.cv is not None and r.cv > 0.10:
                notes.append("- %s/%s: noisy, %.0f%% spread (cv) over the repetitions" % (op, impl, 100 * r.cv))
            if r is not None and r.interrupted > 0.01:
                notes.append("- %s/%s: %.1f%% of timed passes were interrupted by the OS (busy machine)"
                             % (op, impl, 100 * r.interrupted))
    lines.append("")
    if xform_only:
        lines.append("xform only (GLM has no equivalent): %s." % ", ".join(xform_only))
        lines.append("")

    ctx_any = next(iter(contexts.values()))
    def ctx_all(key):
        vals = {impl: c.get(key, "?") for impl, c in contexts.items()}
        uniq = sorted(set(vals.values()))
        if len(uniq) == 1:
            return uniq[0]
        notes.append("- %s differs between the binaries: %s" % (key, vals))
        return " / ".join("%s: %s" % kv for kv in sorted(vals.items()))

    reps = sorted({r.reps for r in results.values() if r.reps})
    lines.append("- CPU: %s, %s cores, %s MHz nominal" % (ctx_all("cpu"), ctx_any.get("num_cpus", "?"),
                                                          ctx_any.get("mhz_per_cpu", "?")))
    lines.append("- compiler: %s" % ctx_all("compiler"))
    lines.append("- flags: `%s` (the same for every binary)" % ctx_all("flags"))
    simd = ", ".join("%s: %s" % (impl, contexts[impl].get("impl_simd", "?")) for impl in IMPLS if impl in contexts)
    lines.append("- SIMD: %s" % simd)
    offset = ctx_all("buffer_offset")
    if offset == "?":
        buffers = ""  # binaries from before the working buffers were aligned
    elif offset == "0":
        buffers = "; working buffers 64-byte aligned"
    else:
        buffers = "; working buffers %s bytes past a 64-byte boundary" % offset
    precision = "float (`<op>_d`: double, the same inputs)" if any(o.endswith("_d") for o in ops) else "float"
    lines.append("- GLM %s; %s; %s seeded inputs per op (seed %s) in blocks of %s%s; medians of %s repetitions"
                 % (ctx_all("glm_version"), precision, ctx_all("pool_items"), ctx_all("seed"), ctx_all("block_items"), buffers,
                    "/".join(str(r) for r in reps) or "?"))
    if loads:
        allv = [v for vs in loads.values() for v in vs]
        lines.append("- load average (1 min, this run included) when the binaries started: %.2f to %.2f"
                     % (min(allv), max(allv)))
    dates = sorted(c.get("date", "") for c in [d.get("context", {}) for d in docs] if c.get("date"))
    if dates:
        lines.append("- date: %s" % (dates[0] if dates[0] == dates[-1] else "%s to %s" % (dates[0], dates[-1])))
    if notes:
        lines.append("")
        lines.append("Notes:")
        lines.extend(notes)
    else:
        lines.append("- checks: every output finite, checksums agree across implementations")

    if args.calls:
        dis = {}
        for impl, c in contexts.items():
            exe = c.get("executable", "")
            d = disassemble(exe)
            if d is not None:
                dis[impl] = d
        if dis:
            lines.append("")
            lines.append("How each timed loop is compiled (objdump of its noinline loop): the widest packed "
                         "float arithmetic (scalar: none), and the calls left out of line:")
            if any(o.startswith(("hier_", "scene_", "batch_")) for o in ops):
                lines.append("")
                lines.append("(The hierarchy, scene-graph and batch passes, `bench::hier_pass`, `bench::scene_pass` and "
                             "`bench::batch_pass`, call into "
                             "the library: for them the library functions reached out of line, calls and tail calls, "
                             "are followed, the width is the widest among them, and every function reached is listed.)")
            lines.append("")
            lines.append("| op | " + " | ".join(i for i in IMPLS if i in dis) + " |")
            lines.append("|---|" + "---|" * len([i for i in IMPLS if i in dis]))
            for op in ops:
                cells = []
                for impl in IMPLS:
                    if impl not in dis:
                        continue
                    w, calls = dis[impl].get(op, ("-" if op in xform_only and impl in GLM_IMPLS else "?", []))
                    cells.append(w + ("; calls " + ", ".join("`%s`" % c for c in calls) if calls else ""))
                lines.append("| %s | %s |" % (op, " | ".join(cells)))
            lines.append("")
            lines.append("(`libm:sqrtf` is usually only the errno path of an inlined `sqrtss`.)")

    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    if args.check and failures:
        print("bench_table.py --check: FAILED for %s" % ", ".join(sorted(set(failures))), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
