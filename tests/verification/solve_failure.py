#!/usr/bin/env python3
"""A load the solid cannot carry must stop the run with exit 3 and a clear message (step,
time, residual history), after cutting the step down to dt_min; summary.json says
"solve_failed" and nothing non-finite is ever written.

  solve_failure.py EXE OUTDIR ROOT
"""
import json
import math
import os
import subprocess
import sys


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    cfg = os.path.join(out, "crush.yaml")
    with open(cfg, "w") as f:
        f.write(f"""name: crush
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
""")
    run = os.path.join(out, "crush")
    proc = subprocess.run([exe, "run", cfg, "-o", run, "--quiet"], capture_output=True, text=True, timeout=300)
    checks = []
    checks.append((f"exit code {proc.returncode} (expected 3)", proc.returncode == 3))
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
    failed = 0
    for text, ok in checks:
        failed += not ok
        print(("ok   " if ok else "FAIL ") + text)
    if failed:
        print(msg)
    print(f"{len(checks) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
