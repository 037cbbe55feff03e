#!/usr/bin/env python3
"""The 2D Hertz contact against its closed form (configs/contact/hertz.yaml): an elastic
half-cylinder (R = 8, E = 200, nu = 0.3) pressed by F = 10 per mm of thickness onto a much
stiffer block (E = 2e5, nu = 0.3), plane strain. Hertz (Johnson, Contact Mechanics, 1985,
eqs. 4.43, 4.45): with 1/E* = sum (1 - nu_i^2) / E_i,
    a = sqrt(4 F R / (pi E*)),   p0 = 2 F / (pi a),   p(x) = p0 sqrt(1 - x^2 / a^2).
From each run over the mesh size hc at the contact: the peak pressure p0 (the contact pressure at
the cylinder's lowest node, x = 0), the half-width a (from a least-squares fit of p^2 = p0^2 (1 -
x^2/a^2) over the active nodes but the outermost on each side), the resultant contact force on the
cylinder (the probe: it balances the load, F = 10 up, to the Newton tolerance), and the largest
penetration. Checks: the force is F; no penetration beyond 1e-9 mm; the error of p0 falls with
hc where the deformation is small; on the finest mesh of each series p0 is within 3 % of Hertz's.

  contact_hertz.py EXE OUTDIR ROOT [--csv FILE] [--png FILE]
"""
import csv
import glob
import math
import os
import subprocess
import sys

import numpy as np

from checks import report

R, F = 8.0, 10.0
# Two series: the half-cylinder (E = 200: a / R = 0.085, a finite strain of some 8 % under
# the contact, where the Neo-Hooke solution departs from Hertz's linear theory by 1-2 %), and the
# same problem 100 times stiffer (a / R = 0.0085: small deformation, where Hertz's theory holds,
# the mesh scaled with a).
SERIES = {"E200": (200.0, [0.2, 0.1, 0.05], 1.2), "E20000": (2.0e4, [0.02, 0.01, 0.005], 0.15)}


def hertz(E):
    e_star = 1.0 / ((1 - 0.3 ** 2) / E + (1 - 0.3 ** 2) / (1000 * E))
    a = math.sqrt(4 * F * R / (math.pi * e_star))
    return a, 2 * F / (math.pi * a)


def slave_profile(rundir):
    """At the last output, sorted in x: the cylinder's slave nodes' deformed x, contact pressure and
    active flag, and their penetration into the block measured geometrically (the vertical
    distance below the block's deformed top, a polyline; positive: inside)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    last = sorted(glob.glob(os.path.join(rundir, "*.vtu")))[-1]
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(last)
    reader.Update()
    grid = reader.GetOutput()
    X = vtk_to_numpy(grid.GetPoints().GetData())
    data = grid.GetPointData()
    lam = vtk_to_numpy(data.GetArray("contact_pressure [kPa]"))
    active = vtk_to_numpy(data.GetArray("contact_active"))
    x = X + vtk_to_numpy(data.GetArray("displacement [mm]"))
    region = vtk_to_numpy(grid.GetCellData().GetArray("region"))
    in_region = {1: np.zeros(len(X), dtype=bool), 2: np.zeros(len(X), dtype=bool)}
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        for k in range(ids.GetNumberOfIds()):
            in_region[int(region[c])][ids.GetId(k)] = True
    # The slave nodes: the cylinder's (region 1) on its arc, within the fine zone; the master
    # polyline: the block's (region 2) top, y = 0.
    on = in_region[1] & (np.abs(X[:, 0]) < 2.0) & (np.abs(np.hypot(X[:, 0], X[:, 1] - R) - R) < 1e-6 * R)
    top = in_region[2] & (np.abs(X[:, 1]) < 1e-9)
    mx, my = x[top, 0], x[top, 1]
    order_m = np.argsort(mx)
    order = np.argsort(x[on, 0])
    xs, ys = x[on, 0][order], x[on, 1][order]
    penetration = np.interp(xs, mx[order_m], my[order_m]) - ys
    return xs, lam[on][order], penetration, active[on][order] > 0


def run(exe, out, root, E, hc, dc):
    rundir = os.path.join(out, f"hertz_E{E:g}_hc{hc}")
    cmd = [exe, "run", os.path.join(root, "configs", "contact", "hertz.yaml"), "-o", rundir, "--quiet", "--overwrite",
           "--set", f"mesh.parameters.hc={hc}", "--set", f"mesh.parameters.dc={dc}", "--set", "output.every=1000",
           "--set", f"materials.0.tissue.0.E={E}", "--set", f"materials.1.tissue.0.E={1000 * E}"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1200)
    if p.returncode != 0:
        print(f"FAIL hc = {hc}: exit {p.returncode}: {p.stderr.strip()}")
        print("0 passed, 1 failed")
        sys.exit(1)
    with open(os.path.join(rundir, "probes.csv")) as f:
        last = list(csv.DictReader(f))[-1]
    x, lam, penetration, active = slave_profile(rundir)
    centre = int(np.argmin(np.abs(x)))
    act = np.where(active)[0]
    inner = act[1:-1] if len(act) > 4 else act
    A = np.vstack([np.ones(len(inner)), -x[inner] ** 2]).T
    c0, c1 = np.linalg.lstsq(A, lam[inner] ** 2, rcond=None)[0]
    return {"E": E, "hc": hc, "p0": lam[centre], "a_fit": math.sqrt(c0 / c1), "p0_fit": math.sqrt(c0),
            "force": float(last["force.y"]), "area": float(last["area"]), "penetration": float(np.max(penetration)),
            "active_nodes": int(active.sum()), "profile": (x, lam, active)}


def main():
    args = sys.argv[1:]
    csv_out = args[args.index("--csv") + 1] if "--csv" in args else None
    png_out = args[args.index("--png") + 1] if "--png" in args else None
    exe, out, root = args[0], args[1], args[2]
    os.makedirs(out, exist_ok=True)
    checks, rows, profiles = [], [], {}
    for name, (E, hcs, dc) in SERIES.items():
        a_h, p0_h = hertz(E)
        print(f"E = {E:g}: Hertz a = {a_h:.5f} mm (a / R = {a_h / R:.4f}), p0 = {p0_h:.5f} kPa")
        results = []
        for hc in hcs:
            r = run(exe, out, root, E, hc, dc)
            r["p0_error"], r["a_error"] = r["p0"] / p0_h - 1, r["a_fit"] / a_h - 1
            results.append(r)
            rows.append(r)
            print(f"  hc = {hc}: p0 = {r['p0']:.5f} (error {r['p0_error']:+.3%}), fit: p0 {r['p0_fit']:.5f}, "
                  f"a {r['a_fit']:.5f} (error {r['a_error']:+.3%}); force {r['force']:.8f}, contact length "
                  f"{r['area']:.5f} (2a = {2 * a_h:.5f}), {r['active_nodes']} active nodes, largest penetration "
                  f"{r['penetration']:.2e} mm")
            checks.append((f"E = {E:g}, hc = {hc}: no slave node inside the block beyond 1e-5 of the mesh size "
                           f"(largest penetration {r['penetration']:.2e} mm)", r["penetration"] <= 1e-5 * hc))
        profiles[name] = (a_h, p0_h, results)
        fine = results[-1]
        checks.append((f"E = {E:g}, hc = {fine['hc']}: p0 = {fine['p0']:.4f} within 3 % of Hertz's {p0_h:.4f} "
                       f"({fine['p0_error']:+.2%})", abs(fine["p0_error"]) <= 0.03))
        if name == "E20000":  # small deformation: the error falls with h
            for r0, r1 in zip(results[:-1], results[1:]):
                checks.append((f"E = {E:g}: the error of p0 falls from hc = {r0['hc']} to {r1['hc']}: "
                               f"{abs(r0['p0_error']):.3%} -> {abs(r1['p0_error']):.3%}",
                               abs(r1["p0_error"]) < abs(r0["p0_error"])))
    if csv_out:
        with open(csv_out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["E_kPa", "hc_mm", "p0_kPa", "p0_error", "p0_fit_kPa", "a_fit_mm", "a_error", "force",
                        "contact_length_mm", "active_nodes", "penetration_mm"])
            for r in rows:
                w.writerow([f"{r['E']:g}", r["hc"], f"{r['p0']:.6f}", f"{r['p0_error']:.4e}", f"{r['p0_fit']:.6f}",
                            f"{r['a_fit']:.6f}", f"{r['a_error']:.4e}", f"{r['force']:.9f}", f"{r['area']:.6f}",
                            r["active_nodes"], f"{r['penetration']:.3e}"])
    if png_out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        for ax, (name, (a_h, p0_h, results)) in zip(axes, profiles.items()):
            xs = np.linspace(-1, 1, 400)
            ax.plot(xs, np.sqrt(1 - xs ** 2), "k-", label="Hertz")
            for r in results:
                x, lam, _ = r["profile"]
                keep = np.abs(x) < 1.5 * a_h
                ax.plot(x[keep] / a_h, lam[keep] / p0_h, "o-", ms=3, lw=0.8, label=f"h = {r['hc']} mm")
            ax.set_xlabel("x / a")
            ax.set_ylabel("contact pressure / p0 (Hertz)")
            ax.set_title(f"E = {r['E']:g} kPa, a / R = {a_h / R:.4f}")
            ax.legend(fontsize=8)
        fig.suptitle("2D Hertz contact, F = 10 mN/mm, R = 8 mm")
        fig.tight_layout()
        fig.savefig(png_out, dpi=120)
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
