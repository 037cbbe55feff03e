#!/usr/bin/env python3
"""4C's regression case cardiovascular0d_4elementwindkessel_structure_direct_ost (three Hex8
cubes, each the closed cavity of its own four-element Windkessel; configs/benchmarks/
windkessel4_4c.yaml is cube 0, the other two change the Windkessel): u_x at t = 1 of each cube's
loaded face against 4C's reference values, into windkessel4_4c.csv (docs/circulation.md).

    tools/bench/windkessel4_4c.py [--exe build/poroheart] [--out tools/bench/results] [--runs out/bench_windkessel4_4c]
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

# Per cube: the Windkessel of 4C's input file and 4C's u_x of its nodes 5, 13 and 21 at t = 1.
CUBES = [
    ({}, -0.23592109321050103),
    ({"C": 0, "R_p": 10, "p0": 0}, -0.007496621150257044),
    ({"C": 1, "R_p": 0.01, "Z_c": 0.5, "L": 0.4, "p_ref": 1, "p0": 0}, -0.05512974452828963),
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_windkessel4_4c"))
    a = ap.parse_args()
    config = os.path.join(common.ROOT, "configs", "benchmarks", "windkessel4_4c.yaml")
    rows = []
    for cube, (changes, reference) in enumerate(CUBES):
        rundir = os.path.join(a.runs, f"cube{cube}")
        run = common.run_poroheart(a.exe, config, rundir, [f"circulation.model.{k}={v}" for k, v in changes.items()])
        if run["rc"] != 0:
            sys.exit(f"cube {cube} failed: {common.first_line(run['stderr'])}")
        with open(os.path.join(rundir, "probes.csv")) as f:
            ux = float(list(csv.DictReader(f))[-1]["x1.x"])
        rows.append({"cube": cube, "u_x_4C": repr(reference), "u_x_poroheart": repr(ux),
                     "difference": f"{abs(ux - reference):.2e}"})
        print(rows[-1])
    with open(os.path.join(a.out, "windkessel4_4c.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
