#!/usr/bin/env python3
"""Viscous history: creep of a unit cube in uniaxial strain (Kelvin-Voigt).

Neo-Hooke (mu, lambda) plus the viscous summand (eta), lateral faces held, a step traction T
on x1. At small strain S11 = (lambda + 2 mu) e + eta de/dt, so the backward-Euler steps of the
code must follow e_{n+1} = (T + eta/dt e_n) / (M + eta/dt), M = lambda + 2 mu, and approach the
creep curve e(t) = T/M (1 - exp(-t M / eta)). Checks that the point history is committed once
per accepted step and read back as the rate.

  creep.py EXE OUTDIR ROOT
"""
import csv
import math
import os
import sys

from checks import report, run_config

MU, LAM, ETA, T, DT, T_END = 1.0, 1.0, 3.0, 3.0e-4, 0.1, 2.0
M = LAM + 2 * MU


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    run, _ = run_config(exe, out, "creep", f"""name: creep
mesh: {{geo: {os.path.join(root, 'meshes', 'unit_box.geo')}, parameters: {{n: 1, hex: 1}}, order: 1}}
materials:
  - {{region: body, tissue: [{{type: neo_hooke, mu: {MU}, lambda: {LAM}}}, {{type: viscous, eta: {ETA}}}]}}
boundary_conditions:
  - {{surface: x0, type: dirichlet, components: [x]}}
  - {{surface: y0, type: dirichlet, components: [y]}}
  - {{surface: y1, type: dirichlet, components: [y]}}
  - {{surface: z0, type: dirichlet, components: [z]}}
  - {{surface: z1, type: dirichlet, components: [z]}}
  - {{surface: x1, type: traction, value: [{T}, 0, 0]}}
time: {{t_end: {T_END}, dt: {DT}}}
solver: {{newton: {{rtol: 1.0e-9, atol: 1.0e-14}}}}
output: {{vtu: false}}
probes:
  - {{name: tip, type: displacement, point: [1, 0.5, 0.5]}}
""")
    rows = list(csv.DictReader(open(os.path.join(run, "probes.csv"))))
    e, worst = 0.0, 0.0
    for r in rows[1:]:
        e = (T + ETA / DT * e) / (M + ETA / DT)
        worst = max(worst, abs(float(r["tip.x"]) - e) / (T / M))
    final = float(rows[-1]["tip.x"])
    creep = T / M * (1 - math.exp(-T_END * M / ETA))
    checks = [
        (f"{len(rows) - 1} steps follow the backward-Euler creep recursion: worst error {worst:.1e} of T/M (< 1e-3)",
         worst < 1e-3 and len(rows) - 1 == round(T_END / DT)),
        (f"final strain {final:.4e} within 5 % of the creep curve {creep:.4e} (backward Euler lags by O(dt))",
         abs(final - creep) < 0.05 * creep),
        (f"the strain still grows at the end (viscous, not elastic): {final:.4e} < T/M = {T / M:.4e}",
         final < 0.99 * T / M),
    ]
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
