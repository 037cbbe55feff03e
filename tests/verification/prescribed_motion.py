#!/usr/bin/env python3
"""A displacement prescribed by expressions of t and x on the whole boundary: the unit cube's six
faces follow u = s(t) G X, G a constant (non-symmetric) matrix and s(t) = sin(pi t / 2). With
no body force the exact solution is that homogeneous motion everywhere, F = I + s G, which every
element represents exactly: the displacement at interior points must match s G X to solver
precision at every step, and the stored energy (strain_energy probe) at t = 1 must be the
compressible Neo-Hooke psi(F) = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2 times the unit volume.

  prescribed_motion.py EXE OUTDIR ROOT
"""
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

from checks import report

MU, LAM = 1.0, 2.0
G = np.array([[0.10, 0.05, 0.00], [0.00, -0.04, 0.02], [0.03, 0.00, 0.08]])
POINTS = {"centre": (0.5, 0.5, 0.5), "inner": (0.25, 0.75, 0.4)}
CASES = [("Hex8", {"n": 2, "hex": 1}, 1), ("Tet4", {"n": 2, "hex": 0}, 1), ("Tet10", {"n": 2, "hex": 0}, 2)]


def s(t):
    return math.sin(math.pi * t / 2)


def config(root, params, order):
    expr = [" + ".join(f"{G[i, j]!r}*{'xyz'[j]}" for j in range(3) if G[i, j]) for i in range(3)]
    value = ", ".join(f'"sin(pi*t/2)*({e})"' for e in expr)
    faces = "".join(f"  - {{surface: {f}, type: dirichlet, value: [{value}]}}\n"
                    for f in ("x0", "x1", "y0", "y1", "z0", "z1"))
    p = ", ".join(f"{k}: {v}" for k, v in params.items())
    probes = "".join(f"  - {{name: {n}, type: displacement, point: {list(x)}}}\n" for n, x in POINTS.items())
    return f"""name: prescribed_motion
mesh: {{geo: {os.path.join(root, 'meshes', 'unit_box.geo')}, parameters: {{{p}}}, order: {order}}}
materials:
  - region: body
    tissue: [{{type: neo_hooke, mu: {MU}, lambda: {LAM}}}]
boundary_conditions:
{faces}time: {{t_end: 1.0, dt: 0.25}}
solver: {{newton: {{rtol: 1.0e-12, atol: 1.0e-13}}}}
output: {{vtu: false}}
probes:
{probes}  - {{name: psi, type: strain_energy}}
"""


def energy(F):
    C = F.T @ F
    lnJ = math.log(np.linalg.det(F))
    return 0.5 * MU * (np.trace(C) - 3.0) - MU * lnJ + 0.5 * LAM * lnJ ** 2


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    checks = []
    for name, params, order in CASES:
        cfg = os.path.join(out, name + ".yaml")
        with open(cfg, "w") as f:
            f.write(config(root, params, order))
        run = os.path.join(out, name)
        proc = subprocess.run([exe, "run", cfg, "-o", run, "--quiet", "--overwrite"], capture_output=True, text=True,
                              timeout=300)
        if proc.returncode != 0:
            checks.append((f"{name}: exit {proc.returncode}: {proc.stderr.strip()}", False))
            continue
        with open(os.path.join(run, "probes.csv")) as f:
            rows = list(csv.DictReader(f))
        err = 0.0
        for r in rows:
            t = float(r["time"])
            for n, X in POINTS.items():
                got = np.array([float(r[f"{n}.{c}"]) for c in "xyz"])
                err = max(err, float(np.abs(got - s(t) * G @ np.array(X)).max()))
        with open(os.path.join(run, "summary.json")) as f:
            psi = json.load(f)["probes"]["psi"]
        psi_exact = energy(np.eye(3) + s(1.0) * G)
        psi_err = abs(psi - psi_exact) / psi_exact
        checks.append((f"{name:6s} interior displacement within {err:.1e} of s(t) G X over {len(rows)} times; stored "
                       f"energy {psi:.10g} analytic {psi_exact:.10g} (relative error {psi_err:.1e})",
                       len(rows) == 5 and err < 1e-10 and psi_err < 1e-8))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
