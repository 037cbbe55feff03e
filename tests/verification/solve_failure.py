#!/usr/bin/env python3
"""A load the solid cannot carry must stop the run with exit 3 and a clear message (step,
time, residual history), after cutting the step down to dt_min; summary.json says
"solve_failed" and nothing non-finite is ever written.

  solve_failure.py EXE OUTDIR ROOT
"""
import json
import math
import os
import sys

from checks import report, run_config


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    run, proc = run_config(exe, out, "crush", f"""name: crush
mesh: {{geo: {os.path.join(root, 'meshes', 'land_beam.geo')}, parameters: {{N: 10}}, order: 1}}
materials:
  - {{region: tissue, tissue: [{{type: neo_hooke, mu: 1.0, lambda: 1.0}}]}}
boundary_conditions:
  - {{surface: x0, type: dirichlet}}
  - {{surface: z0, type: pressure, value: 50.0, scale: linear}}
time: {{t_end: 1.0, dt: 0.5, dt_min: 0.05}}
solver: {{newton: {{max_iterations: 8}}}}
output: {{vtu: false}}
probes:
  - {{name: tip, type: position, point: [10, 0.5, 1]}}
""", expect_code=3)
    checks = []
    msg = proc.stderr
    checks.append(("the message names the step, the time and the residuals",
                   "step" in msg and "t =" in msg and "Newton residuals" in msg))
    summary = {}
    try:
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        pass
    checks.append((f"summary.json status '{summary.get('status')}' (expected solve_failed)",
                   summary.get("status") == "solve_failed"))
    values = []
    with open(os.path.join(run, "probes.csv")) as f:
        for line in f.readlines()[1:]:
            values += [float(v) for v in line.strip().split(",")]
    checks.append((f"probes.csv: {len(values)} values, all finite", all(math.isfinite(v) for v in values)))
    code = report(checks)
    if code:
        print(msg)
    return code


if __name__ == "__main__":
    sys.exit(main())
