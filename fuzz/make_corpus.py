#!/usr/bin/env python3
"""Writes the seed corpus fuzz/corpus/<family>/ (committed; rerun to regenerate, then commit).

Each harness reads a type selector byte, then branch selectors and values (fuzz/fuzz_input.hpp).
The seeds walk every top-level branch of every harness in float and double, once with the rest
zero (the simplest values) and once with fixed pseudo-random bytes, and add the minimized
reproducers of the library bugs the harnesses found (fuzz/findings/, see docs/fuzzing.md).
Files named regression-* (inputs on which a harness's own check was once wrong) are kept.
"""
import os
import random
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
# family -> (number of type selectors, number of top-level branches after the type byte)
FAMILIES = {
    "matrix": (2, 3),
    "decompose": (2, 4),
    "euler": (2, 4),
    "exp_log": (2, 4),
    "quat_interp": (2, 3),
    "rotation_between": (2, 2),
    "hierarchy": (4, 2),
    "scene_graph": (2, 3),
}


def main():
    rng = random.Random(20261224)
    for family, (types, branches) in FAMILIES.items():
        out = os.path.join(HERE, "corpus", family)
        os.makedirs(out, exist_ok=True)
        for name in os.listdir(out):  # regression-* files (inputs that once broke a harness) are kept
            if name.startswith("seed-") or name.startswith("finding-"):
                os.remove(os.path.join(out, name))
        n = 0
        for t in range(types):
            for b in range(branches):
                seeds = [bytes([t, b]), bytes([t, b]) + bytes(rng.randrange(256) for _ in range(96))]
                if family in ("hierarchy", "scene_graph"):  # edit sequences: a few hundred bytes
                    seeds[1] += bytes(rng.randrange(256) for _ in range(400))
                for s in seeds:
                    with open(os.path.join(out, "seed-%03d" % n), "wb") as f:
                        f.write(s)
                    n += 1
        findings = os.path.join(HERE, "findings")
        if os.path.isdir(findings):
            for name in sorted(os.listdir(findings)):
                if name.startswith(family + "-"):
                    shutil.copy(os.path.join(findings, name), os.path.join(out, "finding-" + name[len(family) + 1:]))
        print(family, len(os.listdir(out)), "files")


if __name__ == "__main__":
    main()
