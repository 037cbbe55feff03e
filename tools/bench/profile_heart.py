#!/usr/bin/env python3
"""Where the time of a porous-heart step goes: runs configs/porous_heart.yaml (coarse: h = 5 mm,
dt = 2 ms, VTU output every 10 steps as the config has it) from t = 0 to T with
PETSC_OPTIONS="-log_view :FILE", and splits the run into poroheart's own timings of summary.json
(assembly, linear solve, cell/activation stage, output; the rest is set-up, mesh, LDRB fibers and
probes) and PETSc's events (SNES function/Jacobian evaluations, KSPSolve, the LU factorisation,
MatSolve, ...), per step and in % of the wall time. Writes OUT/profile_heart.json and
OUT/profile_heart.md (a Markdown table) and prints the table.

  tools/bench/profile_heart.py [--t-end 0.3] [--h 5] [--dt 0.002] [--solvers direct,hypre,fieldsplit]
                               [--out DIR] [--exe build/poroheart]

--solvers: the same run (without -log_view) with each solver.linear.type, for the linear-solver ladder
(wall time, Newton and Krylov iterations, the end LV volume and p_max against the direct solve's).
"""
import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

EVENTS = ["SNESSolve", "SNESFunctionEval", "SNESJacobianEval", "SNESLineSearch", "KSPSolve", "KSPSetUp", "PCSetUp",
          "PCApply", "MatLUFactorSym", "MatLUFactorNum", "MatCholFctrSym", "MatCholFctrNum", "MatSolve",
          "MatAssemblyBegin", "MatAssemblyEnd", "MatZeroEntries", "VecAssemblyBegin", "VecAssemblyEnd", "MatMult"]


def parse_log_view(path):
    """{event: (count, seconds)} from a -log_view file (the event table, first stage summed)."""
    events = {}
    if not os.path.exists(path):
        return events, None
    total = None
    with open(path) as f:
        for line in f:
            m = re.match(r"Time \(sec\):\s+([0-9.eE+-]+)", line)
            if m and total is None:
                total = float(m.group(1))
            parts = line.split()
            if len(parts) >= 5 and parts[0] in EVENTS:
                try:
                    count, sec = int(parts[1]), float(parts[3])
                except ValueError:
                    continue
                c0, s0 = events.get(parts[0], (0, 0.0))
                events[parts[0]] = (c0 + count, s0 + sec)
    return events, total


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=0.3, help="s (0.3: the activation's rise to its peak)")
    ap.add_argument("--h", type=float, default=5.0)
    ap.add_argument("--dt", type=float, default=0.002)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_profile"))
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--solvers", default="direct,hypre,fieldsplit", help="'' for none (gamg: displacement-only systems, refused here)")
    a = ap.parse_args()
    common.make_heart_fibers(a.exe)  # the heart config's DTI fiber volume
    os.makedirs(a.out, exist_ok=True)
    rundir = os.path.join(a.runs, "porous_heart")
    os.makedirs(a.runs, exist_ok=True)
    log = os.path.join(a.runs, "log_view.txt")
    if os.path.exists(log):
        os.remove(log)
    sets = [f"mesh.parameters.h={a.h:g}", f"time.dt={a.dt!r}", f"time.t_end={a.t_end!r}"]
    res = common.run_poroheart(a.exe, os.path.join(common.ROOT, "configs", "porous_heart.yaml"), rundir, sets,
                               env={"PETSC_OPTIONS": f"-log_view :{log}"})
    s = res["summary"]
    if res["rc"] != 0 or not s:
        sys.exit(f"porous heart run failed ({res['rc']}): {common.first_line(res['stderr'])}")
    steps = max(1, s["steps"])
    wall = s["wall_time_s"]
    timings = dict(s.get("timings", {}))
    parts = ("residual_assembly", "jacobian_assembly")  # the two parts of "assembly", not added again
    own = sum(v for k, v in timings.items() if k not in parts)
    rows = ([(k if k not in parts else f"  of which {k}", v) for k, v in timings.items()]
            + [("other (set-up, mesh, fibers, probes)", wall - own)])
    events, petsc_total = parse_log_view(log)
    prof = {"config": "configs/porous_heart.yaml", "sets": sets, "steps": s["steps"], "dofs": s["dofs"],
            "newton_iterations": s["newton_iterations"], "linear_iterations": s["linear_iterations"],
            "wall_time_s": wall, "cpu_time_s": s.get("cpu_time_s"), "peak_rss_mb": s["peak_rss_mb"],
            "timings": timings, "petsc_events": {k: {"count": c, "s": t} for k, (c, t) in events.items()},
            "petsc_total_s": petsc_total, "load_average": common.load_average(), "stages": s.get("stages"),
            "linear_solver": "direct (MUMPS LU)"}
    with open(os.path.join(a.out, "profile_heart.json"), "w") as f:
        json.dump(prof, f, indent=1)
    lines = [f"Porous heart, h = {a.h:g} mm ({s['mesh']['cells']} Tet4, {s['dofs']['total']} dofs), dt = {a.dt * 1e3:g} ms, "
             f"t in [0, {a.t_end:g}] s (the seed activation rises from about 0.1 s; before it a step is one residual check): {s['steps']} steps, {s['newton_iterations']} Newton iterations "
             f"({s['newton_iterations'] / steps:.2f} per step), wall {wall:.1f} s, CPU {s.get('cpu_time_s', 0):.1f} s, "
             f"peak RSS {s['peak_rss_mb']:.0f} MB, load average {prof['load_average']} (2 cores, shared).", "",
             "| part (poroheart timings) | total (s) | per step (ms) | % of wall |", "|---|---|---|---|"]
    for k, v in rows:
        lines.append(f"| {k} | {v:.2f} | {1e3 * v / steps:.1f} | {100 * v / wall:.1f} |")
    if events:
        lines += ["", "| PETSc event (-log_view) | count | total (s) | per step (ms) | % of wall |", "|---|---|---|---|---|"]
        for k in EVENTS:
            if k in events:
                c, t = events[k]
                lines.append(f"| {k} | {c} | {t:.2f} | {1e3 * t / steps:.1f} | {100 * t / wall:.1f} |")
    else:
        lines += ["", "(no -log_view output: PETSC_OPTIONS was not read)"]
    solver_rows = []
    for solver in [x for x in a.solvers.split(",") if x]:
        if solver == "direct":
            r2, s2 = res, s
        else:
            r2 = common.run_poroheart(a.exe, os.path.join(common.ROOT, "configs", "porous_heart.yaml"),
                                      os.path.join(a.runs, "solver_" + solver), sets + [f"solver.linear.type={solver}"])
            s2 = r2["summary"]
        if r2["rc"] == 0 and s2:
            solver_rows.append({"solver": solver, "status": "ok", "wall_time_s": s2["wall_time_s"],
                                "solve_s": s2.get("timings", {}).get("solve"), "newton": s2["newton_iterations"],
                                "krylov": s2["linear_iterations"], "peak_rss_mb": s2["peak_rss_mb"],
                                "lv_volume": s2["probes"]["lv_volume"], "p_max": s2["probes"]["p_max"]})
        else:
            solver_rows.append({"solver": solver, "status": f"exit {r2['rc']}: " + ((s2 or {}).get("message") or
                                                                                 common.first_line(r2["stderr"]))[:150]})
    if solver_rows:
        ref = solver_rows[0]
        lines += ["", "Linear-solver ladder (the same run, solver.linear.type):", "",
                  "| solver | status | wall (s) | linear solve (s) | Newton | Krylov | RSS (MB) | LV volume rel. diff | p_max rel. diff |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in solver_rows:
            if r["status"] == "ok":
                dv = abs(r["lv_volume"] - ref["lv_volume"]) / abs(ref["lv_volume"]) if ref["status"] == "ok" else float("nan")
                dp = abs(r["p_max"] - ref["p_max"]) / max(abs(ref["p_max"]), 1e-30) if ref["status"] == "ok" else float("nan")
                lines.append(f"| {r['solver']} | ok | {r['wall_time_s']:.1f} | {r['solve_s'] or float('nan'):.1f} | {r['newton']} | "
                             f"{r['krylov']} | {r['peak_rss_mb']:.0f} | {dv:.1e} | {dp:.1e} |")
            else:
                lines.append(f"| {r['solver']} | {r['status']} | | | | | | | |")
        prof["linear_solvers"] = solver_rows
        with open(os.path.join(a.out, "profile_heart.json"), "w") as f:
            json.dump(prof, f, indent=1)
    text = "\n".join(lines) + "\n"
    with open(os.path.join(a.out, "profile_heart.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
