#!/usr/bin/env python3
"""Work-precision of the 3D-0D coupling: the thick neo-Hookean sphere filled through a two-element
Windkessel (configs/benchmarks/sphere_windkessel.yaml) over the mesh size h and the step dt
(theta = 1/2), against the closed-form p(V) ODE of tests/verification/sphere_windkessel.py.
Writes one row per run: h, dt, dofs, wall time, Newton iterations, the relative errors of p and V
(max over t) against the exact ODE and the space part of them (against the same ODE stepped with
the run's steps), and a figure of error against wall time.

    tools/bench/sphere_windkessel.py [--quick] [--exe build/poroheart] [--out tools/bench/results]
                                     [--runs out/bench_sphere]
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

sys.path.insert(0, os.path.join(common.ROOT, "tests", "verification"))
import sphere_windkessel as sphere  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="h 3, 2 and dt 0.02, 0.01 only")
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_sphere"))
    a = ap.parse_args()
    hs = [3.0, 2.0] if a.quick else [3.0, 2.0, 1.5, 1.2]
    dts = [0.02, 0.01] if a.quick else [0.02, 0.01, 0.005]
    os.makedirs(a.out, exist_ok=True)
    os.makedirs(a.runs, exist_ok=True)
    rows = []
    for h in hs:
        for dt in dts:
            t, p, v, summary = sphere.run(a.exe, a.runs, common.ROOT, h, dt)
            e = sphere.errors(t, p, v)
            rows.append({"h": h, "dt": dt, "dofs": summary["dofs"]["total"], "wall_s": round(summary["wall_time_s"], 2),
                         "newton": summary["newton_iterations"], "p_error": f"{e['p']:.3e}",
                         "V_error": f"{e['V']:.3e}", "p_space_error": f"{e['p_space']:.3e}",
                         "V_space_error": f"{e['V_space']:.3e}", "p_time_error": f"{e['p_time']:.3e}"})
            print(rows[-1], flush=True)
    with open(os.path.join(a.out, "sphere_windkessel.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for dt in dts:
        sel = [r for r in rows if r["dt"] == dt]
        ax.loglog([r["wall_s"] for r in sel], [float(r["p_error"]) for r in sel], "o-", label=f"p, dt = {dt} s")
        ax.loglog([r["wall_s"] for r in sel], [float(r["p_space_error"]) for r in sel], "x--", lw=0.8,
                  label=f"p, space part, dt = {dt} s")
    ax.set_xlabel("wall time (s, 1 core)")
    ax.set_ylabel("relative error of p (max over t)")
    ax.set_title("sphere + Windkessel: h = " + ", ".join(f"{h:g}" for h in hs) + " mm (Tet10 mixed)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "sphere_windkessel.png"), dpi=120)
    print("wrote", os.path.join(a.out, "sphere_windkessel.csv"))


if __name__ == "__main__":
    main()
