#!/usr/bin/env python3
"""The step predictor and Newton's tolerance on the quick porous heart (configs/porous_heart.yaml,
h = 4, 900 steps, one process): each rtol with and without the predictor (solver.newton.predictor),
timed, and its probes against a tight reference (Newton proper, a fresh Jacobian every iteration,
rtol 1e-8: the round-off floor of this scene, tools/bench/heart_speed.py).

Probe difference: max over time of |run - reference| / max |reference|, worst probe column (as
heart_speed.py). Runs one at a time; the table gives the load average at each start.

Writes OUT/newton_predictor.csv and OUT/newton_predictor.md.

  tools/bench/newton_predictor.py [--out tools/bench/results] [--exe build/poroheart] [--runs /tmp/newton_predictor]
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from heart_speed import difference, probes  # noqa: E402

CONFIG = os.path.join(common.ROOT, "configs", "porous_heart.yaml")
REFERENCE = ["solver.newton.rtol=1.0e-8", "solver.newton.jacobian_reuse=0", "solver.newton.predictor=false"]
RTOLS = ["1.0e-6", "5.0e-6", "1.0e-5", "1.0e-4"]


def run(exe, out, sets):
    cmd = [exe, "run", CONFIG, "-o", out, "--quiet", "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    load = os.getloadavg()[0]
    print(" ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f), load


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--runs", default="/tmp/newton_predictor")
    a = ap.parse_args()
    os.makedirs(a.runs, exist_ok=True)
    ref_dir = os.path.join(a.runs, "reference")
    s, load = run(a.exe, ref_dir, REFERENCE)
    ref = probes(ref_dir)
    rows = [{"rtol": "1.0e-8", "predictor": "reference", "load_avg": round(load, 2), "wall_s": round(s["wall_time_s"], 2),
             "cpu_s": round(s["cpu_time_s"], 2), "newton": s["newton_iterations"],
             "residuals": s["assemblies"]["residual"], "jacobians": s["assemblies"]["jacobian"],
             "max_probe_rel_diff": 0.0, "worst_probe": ""}]
    for rtol in RTOLS:
        for predictor in ("false", "true"):
            d = os.path.join(a.runs, f"rtol{rtol}_predictor_{predictor}")
            s, load = run(a.exe, d, [f"solver.newton.rtol={rtol}", f"solver.newton.predictor={predictor}"])
            diff, probe = max((v, k) for k, v in difference(probes(d), ref).items())
            rows.append({"rtol": rtol, "predictor": predictor, "load_avg": round(load, 2),
                         "wall_s": round(s["wall_time_s"], 2), "cpu_s": round(s["cpu_time_s"], 2),
                         "newton": s["newton_iterations"], "residuals": s["assemblies"]["residual"],
                         "jacobians": s["assemblies"]["jacobian"], "max_probe_rel_diff": f"{diff:.2e}",
                         "worst_probe": probe})
    fields = list(rows[0])
    common.write_csv(os.path.join(a.out, "newton_predictor.csv"), rows, fields)
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [f"# The step predictor and Newton's rtol on the quick porous heart ({stamp}, {platform.node()}, 1 process)",
             "",
             "Made by tools/bench/newton_predictor.py: configs/porous_heart.yaml as shipped (h = 4, 7 067 Tet4, "
             "900 steps, Jacobian reuse 0.1, LDL^T) but for rtol and solver.newton.predictor; the reference is "
             "Newton proper at rtol 1e-8 without the predictor. Probe difference: max over time of |run - reference| "
             "/ max |reference|, worst column. predictor false is the stepper without a predictor (a step starts "
             "from the last state); true starts from the step with the acceleration extrapolated linearly from the "
             "last two, u_n + dt v_n + dt^2 (a_n + dt (a_n - a_{n-1}) / (t_n - t_{n-1})) (theta = 1), "
             "rtol relative to ||R|| of u_n (with a kept Jacobian J: its linearisation ||R(u_p) - J (u_p - u_n)||).",
             "",
             "| " + " | ".join(fields) + " |", "|" + "---|" * len(fields)]
    lines += ["| " + " | ".join(str(r[k]) for k in fields) + " |" for r in rows]
    with open(os.path.join(a.out, "newton_predictor.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {a.out}/newton_predictor.csv and .md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
