#!/usr/bin/env python3
"""Work-precision benchmark of the Darcy perfusion: Terzaghi and Mandel.

Each verification case runs over a ladder that refines space and time together, for
  - th_cn:   Taylor-Hood Tri6/Tri3, Crank-Nicolson (theta = 0.5)   [the shipped default]
  - th_be:   Taylor-Hood Tri6/Tri3, backward Euler (theta = 1)
  - p1_cn:   stabilised equal-order P1-P1 Tri3, Crank-Nicolson
  - p1_be:   stabilised equal-order P1-P1 Tri3, backward Euler
and writes OUT/poro.csv (dofs, steps, Newton and Krylov iterations, wall and CPU time, peak RSS,
relative space-time L2 error of the pore pressure; wall time without the comparison with the
analytic series, which is timed apart) and OUT/terzaghi.png, OUT/mandel.png (error
against wall time, log-log, one line per method). It also runs the shipped configs as they are
(terzaghi, mandel, poro_hex8_4c) into OUT/poro_shipped.csv, with their final probes.

  tools/bench/poro.py [--quick] [--out DIR] [--exe build/poroheart]
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

ROOT = common.ROOT
METHODS = {"th_cn": (2, 0.5), "th_be": (2, 1.0), "p1_cn": (1, 0.5), "p1_be": (1, 1.0)}


def settings(case, method, level):
    order, theta = METHODS[method]
    r = 2 ** level
    if case == "terzaghi":
        ny = 10 * r
        sets = [f"mesh.parameters.ny={ny}", f"time.dt={2.0 / r}", f"time.dt_initial={0.008 / r}"]
        if order == 1:  # square cells (the stabilisation scales with the longest edge)
            sets += [f"mesh.parameters.Lx={10.0 / ny}", "probes.0.point=[0,0]", "probes.1.point=[0,5]",
                     "probes.2.point=[0,10]"]
    else:  # P1-P1 on square cells, Taylor-Hood on 6:1 cells (the pressure varies along x only)
        nx = 12 * r
        sets = [f"mesh.parameters.nx={nx}", f"mesh.parameters.ny={nx if order == 1 else 2 * r}",
                f"time.dt={0.04 / r}", f"time.dt_initial={4e-5 / r}"]
    return sets + [f"mesh.order={order}", f"time.theta={theta}", "output.vtu=false"]


def run_case(exe, case, method, level, out):
    config = os.path.join(ROOT, "configs", "benchmarks", case + ".yaml")
    rundir = os.path.join(out, "runs", f"{case}_{method}_{level}")
    res = common.run_poroheart(exe, config, rundir, settings(case, method, level))
    if res["rc"] != 0 or not res["summary"]:
        print(f"  {case} {method} {level}: failed ({res['rc']}): {res['stderr'].strip()[:300]}")
        return None
    s = res["summary"]
    row = {"case": case, "method": method, "level": level}
    row.update(common.metrics(s))
    # The comparison with the analytic series is timed apart and left out of the run time.
    row["wall_time_s"] = round(s["wall_time_s"] - s["timings"]["verification"], 3)
    row["verification_s"] = round(s["timings"]["verification"], 3)
    row["error"] = s["errors"]["pressure_l2_relative"]
    row["load_average"] = common.load_average()
    return row


def plot(rows, case, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for method in METHODS:
        pts = sorted((r["wall_time_s"], r["error"]) for r in rows if r["case"] == case and r["method"] == method)
        if pts:
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=method)
    ax.axhline(1e-3, color="gray", ls="--", lw=0.8, label="target 1e-3")
    ax.set_xlabel("wall time (s, 1 core)")
    ax.set_ylabel("relative L2 error of p over space and time")
    ax.set_title(f"{case}: work-precision (h and dt refined together)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def run_shipped(exe, out):
    """The shipped configs unchanged: dofs, steps, wall time, error, the final probes."""
    rows = []
    for case in ("terzaghi", "mandel", "poro_hex8_4c"):
        config = os.path.join(ROOT, "configs", "benchmarks", case + ".yaml")
        res = common.run_poroheart(exe, config, os.path.join(out, "runs", f"{case}_shipped"), ["output.vtu=false"])
        s = res["summary"]
        if res["rc"] != 0 or not s:
            print(f"  {case} (shipped): failed ({res['rc']}): {res['stderr'].strip()[:300]}")
            continue
        verification = s.get("timings", {}).get("verification", 0.0)
        row = {"case": case}
        row.update(common.metrics(s))
        row["wall_time_s"] = round(s["wall_time_s"] - verification, 3)
        row["error"] = s.get("errors", {}).get("pressure_l2_relative", "")
        row["probes"] = json.dumps(s["probes"])
        row["load_average"] = common.load_average()
        rows.append(row)
        print(f"  {case:12s} shipped: dofs {row['dofs']:6d} steps {row['steps']:5d} wall {row['wall_time_s']:8.2f} s "
              f"error {row['error']}", flush=True)
    common.write_csv(os.path.join(out, "poro_shipped.csv"), rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="the three coarsest levels only")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench_poro"))
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "poroheart"))
    ap.add_argument("--only", default="", help="case_method prefixes to run, comma separated (all by default)")
    ap.add_argument("--runs", default=None, help="run directories go under RUNS/runs (default: OUT)")
    ap.add_argument("--shipped-only", action="store_true", help="only the shipped configs (poro_shipped.csv)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    run_shipped(args.exe, args.runs or args.out)
    if args.shipped_only:
        return
    levels = {"terzaghi": range(3 if args.quick else 5), "mandel": range(3 if args.quick else 4)}
    rows = []
    for case, lv in levels.items():
        for method in METHODS:
            if args.only and not any(f"{case}_{method}".startswith(o) for o in args.only.split(",")):
                continue
            for level in lv:
                r = run_case(args.exe, case, method, level, args.runs or args.out)
                if r:
                    rows.append(r)
                    print(f"  {case:9s} {method:6s} level {level}: dofs {r['dofs']:6d} steps {r['steps']:5d} "
                          f"wall {r['wall_time_s']:8.2f} s  error {r['error']:.3e}", flush=True)
    common.write_csv(os.path.join(args.out, "poro.csv"), rows)
    for case in levels:
        plot(rows, case, os.path.join(args.out, f"{case}.png"))
    print(f"wrote {args.out}/poro.csv, terzaghi.png, mandel.png")


if __name__ == "__main__":
    main()
