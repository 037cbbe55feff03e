#!/usr/bin/env python3
"""Convergence of the mortar mesh tying (issue 19) on a curved interface, against a manufactured
solution: the 2D finite-strain poroelastic solution of tools/mms/poro_mms.py (its body force and
fluid source, derived there with sympy from the equations, not from poroheart's code) on the unit
square cut into two porous bodies meshed on their own (meshes/square_with_disk.geo): a disk of
radius 0.3 (cell size h, the slave side) and the square around it (1.7 h, the master side). Their
two polygonal circles neither share nodes nor coincide. The tie carries u and p (pore_pressure:
continuous). Equal-order P1-P1 (Tri3), theta = 0.5, the solution polynomial in t (no time error).

Measured at t = 1, over both bodies: the L2 and H1 errors of u and the L2 error of p (poroheart's
error_norm probes against the exact fields), and the discrete L2 error of the multiplier, the
interface traction t_j at the slave nodes against the exact P n (first Piola–Kirchhoff stress of
the exact solution, n the disk's outward normal), weighted by the nodes' shares of the circle,
relative to the exact traction's norm. Beside them, the same problem on one conforming mesh of
both bodies (the same cell sizes, the circle shared at size h).

Expected, as for P1-P1 on one mesh (poro_mms.py): u L2 order 2, u H1 1, p L2 between 1 and 2;
the multiplier at least 1/2 (asserted > 0.5; the dual mortar multiplier converges in H^-1/2 at
order 1, in the discrete L2 norm here). A mutant, the interface made impervious for the fluid
(pore_pressure: impervious, the pressure no longer tied), must lose the order of p (asserted < 0.5):
the study can fail.

    mortar_mms.py EXE --out DIR [--quick] [--check] [--csv FILE] [--plot FILE.png]
tools/bench/run_all.sh runs the full ladder into tools/bench/results/mortar_mms.csv and .png (the
errors against the wall time, tied and conforming).
"""
import argparse
import csv
import glob
import math
import os
import subprocess
import sys

import numpy as np
import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import poro_mms as pm  # noqa: E402
from mms_common import error_probes, q  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RADIUS, RATIO, DT, THETA = 0.3, 1.7, 1 / 8, 0.5


def config(h, conforming, fluid="continuous"):
    e = pm.texts(2, "polynomial")
    a = math.radians(pm.FIBER_DEG)
    fibers = f"{{f: [{math.cos(a)!r}, {math.sin(a)!r}, 0], s: [{-math.sin(a)!r}, {math.cos(a)!r}, 0]}}"
    tissue = f"[{{type: neo_hooke, mu: {pm.MU}, lambda: {pm.LAMBDA}}}]"
    bcs = "".join(f"  - {{surface: {s}, type: dirichlet}}\n  - {{surface: {s}, type: fluid_pressure, value: 0.0}}\n"
                  for s in ("x0", "x1", "y0", "y1"))
    interfaces = "" if conforming else (
        f"interfaces:\n  - {{name: circle, kind: tie, slave: disk, master: hole, pore_pressure: {fluid}}}\n")
    steps = round(1 / DT)
    return f"""# Mortar tying convergence on a curved interface (tools/mms/mortar_mms.py, generated).
name: mortar_mms
mesh: {{geo: {ROOT}/meshes/square_with_disk.geo, parameters: {{r: {RADIUS}, h_in: {h!r}, h_out: {RATIO * h!r},
        conforming: {int(conforming)}}}}}
materials:
  - {{region: inner, tissue: {tissue}, fibers: {fibers}}}
  - {{region: outer, tissue: {tissue}, fibers: {fibers}}}
solid:
  body_force: [{", ".join(q(c) for c in e["b"])}]
perfusion:
  porosity: {{type: neo_hooke, kappa: {pm.KAPPA}, eta: 0.0, phi0: {pm.PHI0}}}
  permeability: {{type: transversely_isotropic, k_f: {pm.K_F}, k_t: {pm.K_T}}}
  fluid: {{viscosity: {pm.VISCOSITY}}}
  source: {q(e["s"])}
{interfaces}boundary_conditions:
{bcs}time: {{t_end: 1.0, dt: {DT!r}, theta: {THETA}}}
solver:
  newton: {{rtol: 1.0e-10, atol: 1.0e-11, max_iterations: 25}}
output: {{every: {steps}, fields: [displacement, pressure, region{"" if conforming else ", interface_traction"}]}}
probes:
{error_probes(e)}"""


def exact_traction():
    """P n at t = 1 on the circle as a function of (x, y): P = F S, S = mu (I - C^-1)
    + lambda ln J C^-1 - J p C^-1 (plane strain), n the disk's outward normal."""
    d = pm.derive(2, "polynomial")
    x, y = pm.X[0], pm.X[1]
    F = sp.eye(3)
    F[:2, :2] += d["grad"]
    C = F.T * F
    Ci = C.inv()
    J = F.det()
    S = pm.MU * (sp.eye(3) - Ci) + pm.LAMBDA * sp.log(J) * Ci - J * d["p"] * Ci
    P = (F * S).subs(pm.T, 1)[:2, :2]
    f = sp.lambdify((x, y), P, "numpy")

    def t(px, py):
        n = np.array([px - 0.5, py - 0.5])
        n /= np.linalg.norm(n)
        return np.array(f(px, py), dtype=float) @ n

    return t


def multiplier_error(run_dir, traction):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(sorted(glob.glob(os.path.join(run_dir, "*.vtu")))[-1])
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData())[:, :2]
    pd = g.GetPointData()
    lam = next(vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())
               if pd.GetArrayName(i).startswith("interface_traction"))[:, :2]
    region = vtk_to_numpy(g.GetCellData().GetArray("region"))
    inner = set()
    for c in range(g.GetNumberOfCells()):
        if region[c] == 1:
            ids = g.GetCell(c).GetPointIds()
            inner.update(ids.GetId(k) for k in range(ids.GetNumberOfIds()))
    on = np.array(sorted(i for i in inner if abs(np.linalg.norm(pts[i] - 0.5) - RADIUS) < 1e-9))
    angle = np.arctan2(pts[on, 1] - 0.5, pts[on, 0] - 0.5)
    order = np.argsort(angle)
    on, angle = on[order], angle[order]
    gaps = np.diff(np.concatenate([angle, [angle[0] + 2 * np.pi]])) * RADIUS
    w = 0.5 * (gaps + np.roll(gaps, 1))  # each node's share of the circle
    exact = np.array([traction(*pts[i]) for i in on])
    err = np.sqrt(np.sum(w * np.sum((lam[on] - exact) ** 2, axis=1)))
    return err / np.sqrt(np.sum(w * np.sum(exact ** 2, axis=1)))


def run(exe, out, name, text):
    os.makedirs(out, exist_ok=True)
    cfg = os.path.join(out, name + ".yaml")
    with open(cfg, "w") as f:
        f.write(text)
    run_dir = os.path.join(out, name)
    p = subprocess.run([exe, "run", cfg, "-o", run_dir, "--quiet", "--overwrite"], capture_output=True, text=True,
                       timeout=3000)
    if p.returncode != 0:
        sys.exit(f"FAIL {name}: exit {p.returncode}: {p.stderr.strip()[-3000:]}")
    import json
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    return run_dir, s


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, key, title in zip(axes, ("e_u_L2", "e_u_H1", "e_p_L2"), ("u, L2", "u, H1", "p, L2")):
        for case, style in (("tied", "o-"), ("conforming", "s--")):
            r = [x for x in rows if x["case"] == case]
            ax.loglog([x["wall_time_s"] for x in r], [x[key] for x in r], style, label=case)
        ax.set_xlabel("wall time (s, 1 core)")
        ax.set_title(f"error of {title}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("Mortar tying on a curved interface (P1-P1, h_master = 1.7 h_slave) against one conforming mesh")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("exe")
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true", help="h = 1/16, 1/32, 1/64 only, no conforming runs (the ctest)")
    ap.add_argument("--check", action="store_true", help="exit 1 when an order is outside its range")
    ap.add_argument("--csv")
    ap.add_argument("--plot", help="a figure of the errors against the wall time")
    a = ap.parse_args()
    hs = [1 / 16, 1 / 32, 1 / 64] if a.quick else [1 / 8, 1 / 16, 1 / 32, 1 / 64, 1 / 128]
    traction = exact_traction()
    rows, problems = [], []
    # --quick (the ctest): no conforming reference, the mutant on two meshes.
    cases = ("tied", "mutant_impervious") if a.quick else ("tied", "conforming", "mutant_impervious")
    for case in cases:
        prev = None
        for h in (hs[:2] if a.quick else hs[:3]) if case == "mutant_impervious" else hs:
            name = f"{case}_h{round(1 / h)}"
            text = config(h, case == "conforming", "impervious" if case == "mutant_impervious" else "continuous")
            run_dir, s = run(a.exe, a.out, name, text)
            row = {"case": case, "h_slave": h, "h_master": RATIO * h,
                   "dofs": s["dofs"]["total"], "e_u_L2": s["probes"]["e_u_L2"], "e_u_H1": s["probes"]["e_u_H1"],
                   "e_p_L2": s["probes"]["e_p_L2"],
                   "e_lambda_L2_rel": multiplier_error(run_dir, traction) if case != "conforming" else "",
                   "newton_iterations": s["newton_iterations"], "wall_time_s": round(s["wall_time_s"], 3)}
            for key in ("e_u_L2", "e_u_H1", "e_p_L2", "e_lambda_L2_rel"):
                row["order_" + key] = "" if prev is None or row[key] == "" else round(
                    math.log(prev[key] / row[key]) / math.log(prev["h_slave"] / h), 3)
            rows.append(row)
            print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)
            prev = row
        last = rows[-1]
        limits = {"e_u_L2": (1.75, 2.5), "e_u_H1": (0.75, 1.5), "e_p_L2": (0.75, 2.5), "e_lambda_L2_rel": (0.5, 3.0)}
        for key, (lo, hi) in limits.items():
            got = last["order_" + key]
            if got == "":
                continue
            if case == "mutant_impervious":
                if key != "e_p_L2":
                    continue
                ok = got < 0.5
                print(f"{'ok  ' if ok else 'FAIL'} {case}: {key} order {got} (p no longer tied: asserted < 0.5)")
            else:
                ok = lo <= got <= hi
                print(f"{'ok  ' if ok else 'FAIL'} {case}: {key} order {got} (asserted in [{lo}, {hi}])")
            if not ok:
                problems.append(f"{case} {key}")
    csv_path = a.csv or os.path.join(a.out, "mortar_mms.csv")
    keys = list(rows[0].keys())
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    if a.plot:
        plot(rows, a.plot)
    print(f"{len(problems)} problems; {csv_path}")
    return 1 if problems and a.check else 0


if __name__ == "__main__":
    sys.exit(main())
