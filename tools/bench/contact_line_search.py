#!/usr/bin/env python3
"""The semi-smooth Newton of the 2D Hertz contact (configs/contact/hertz.yaml at hc = 0.05 mm)
with each of PETSc's line searches (basic: the full step; l2; cp; bt) and complementarity
parameters c from 10 to 1e5: load steps, Newton iterations, or the failure, into
contact_line_search.csv (docs/contact.md: why contact scenes take l2).

    tools/bench/contact_line_search.py [--exe build/poroheart] [--out tools/bench/results] [--runs out/bench_contact_ls]
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_contact_ls"))
    a = ap.parse_args()
    config = os.path.join(common.ROOT, "configs", "contact", "hertz.yaml")
    rows = []
    for ls in ("basic", "l2", "cp", "bt"):
        for c in (10, 100, 1000, 10000, 100000):
            rundir = os.path.join(a.runs, f"{ls}_c{c}")
            run = common.run_poroheart(a.exe, config, rundir, ["mesh.parameters.hc=0.05", f"interfaces.0.c={c}",
                                                               f"solver.newton.line_search={ls}", "output.vtu=false"],
                                       timeout=600)
            ok = run["rc"] == 0 and run["summary"] is not None
            m = common.metrics(run["summary"]) if ok else {}
            rows.append({"line_search": ls, "c": c, "converged": ok, "steps": m.get("steps", ""),
                         "newton_iterations": m.get("newton_iterations", ""),
                         "wall_time_s": m.get("wall_time_s", "")})
            print(rows[-1], flush=True)
    with open(os.path.join(a.out, "contact_line_search.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
