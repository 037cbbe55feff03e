#!/usr/bin/env python3
"""The seed's contact of a porous medium and a solid (configs/contact/seed_porous_solid.yaml,
§5.1.3.3): runs it and draws, at four times (pressed, held, sliding, slid), the pore pressure in
the porous block on the deformed mesh with the solid block's outline, and the contact pressure
along the solid's bottom; and the probes over time (the contact force, the pore pressure at two
points). Writes seed_contact.png, seed_contact_probes.csv, seed_contact_pressure.csv (the
profiles) and seed_contact_run.csv.

    tools/bench/seed_contact.py [--exe build/poroheart] [--out tools/bench/results] [--runs out/bench_seed_contact]
"""
import argparse
import csv
import glob
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

TIMES = (1.0, 2.0, 4.0, 6.0)


def read_vtu(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    X = vtk_to_numpy(g.GetPoints().GetData())[:, :2]
    pd = g.GetPointData()
    a = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    region = vtk_to_numpy(g.GetCellData().GetArray("region"))
    cells = [[g.GetCell(c).GetPointId(k) for k in range(4)] for c in range(g.GetNumberOfCells())]
    return X, a, np.array(cells), region


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_seed_contact"))
    a = ap.parse_args()
    config = os.path.join(common.ROOT, "configs", "contact", "seed_porous_solid.yaml")
    run = common.run_poroheart(a.exe, config, a.runs, ["output.every=20"])
    if run["rc"] != 0:
        sys.exit(f"the run failed: {common.first_line(run['stderr'])}")
    shutil.copyfile(os.path.join(a.runs, "probes.csv"), os.path.join(a.out, "seed_contact_probes.csv"))
    with open(os.path.join(a.out, "seed_contact_run.csv"), "w", newline="") as f:
        m = common.metrics(run["summary"])
        w = csv.DictWriter(f, fieldnames=list(m))
        w.writeheader()
        w.writerow(m)
    with open(os.path.join(a.runs, "probes.csv")) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["time"]) for r in rows])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.tri import Triangulation

    files = sorted(glob.glob(os.path.join(a.runs, "*.vtu")))
    step_dt = 0.05 * 20  # output.every = 20 steps of 0.05 s
    fig = plt.figure(figsize=(12, 9))
    for k, time in enumerate(TIMES):
        X, arr, cells, region = read_vtu(files[int(round(time / step_dt))])
        x = X + arr["displacement [mm]"][:, :2]
        porous = cells[region == 1]
        tri = Triangulation(x[:, 0], x[:, 1], np.vstack([porous[:, [0, 1, 2]], porous[:, [0, 2, 3]]]))
        ax = fig.add_subplot(3, 2, k + 1)
        pc = ax.tripcolor(tri, arr["pressure [kPa]"], shading="gouraud", cmap="coolwarm", vmin=-0.8, vmax=0.8)
        solid = cells[region == 2]
        for c in solid:
            ax.fill(x[c, 0], x[c, 1], color="0.8", lw=0)
        ax.set_aspect("equal")
        ax.set_xlim(-1, 31)
        ax.set_ylim(-0.5, 21)
        ax.set_title(f"t = {time:g} s: pore pressure (kPa)")
        fig.colorbar(pc, ax=ax, shrink=0.7)
    ax = fig.add_subplot(3, 2, 5)
    profile = open(os.path.join(a.out, "seed_contact_pressure.csv"), "w", newline="")
    pw = csv.writer(profile)
    pw.writerow(["time_s", "x_mm", "contact_pressure_kPa"])
    for time in TIMES:
        X, arr, cells, region = read_vtu(files[int(round(time / step_dt))])
        on = np.zeros(len(X), dtype=bool)
        on[np.unique(cells[region == 2])] = True
        on &= np.abs(X[:, 1] - 10.0) < 1e-9
        x = X[on, 0] + arr["displacement [mm]"][on, 0]
        order = np.argsort(x)
        ax.plot(x[order], arr["contact_pressure [kPa]"][on][order], "o-", ms=3, label=f"t = {time:g} s")
        for xi, li in zip(x[order], arr["contact_pressure [kPa]"][on][order]):
            pw.writerow([time, f"{xi:.4f}", f"{li:.4f}"])
    profile.close()
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("contact pressure (kPa)")
    ax.set_title("contact pressure along the solid's bottom")
    ax.legend(fontsize=8)
    ax = fig.add_subplot(3, 2, 6)
    ax.plot(t, [float(r["force.y"]) / 100 for r in rows], label="contact force / 100 (mN/mm)")
    ax.plot(t, [float(r["p_under"]) for r in rows], label="p at (15, 8) (kPa)")
    ax.plot(t, [float(r["p_ahead"]) for r in rows], label="p at (25, 8) (kPa)")
    ax.set_xlabel("t (s)")
    ax.set_title("pressed (0-1 s), held (1-2 s), slid 8 mm (2-6 s)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "seed_contact.png"), dpi=100)
    print("wrote", os.path.join(a.out, "seed_contact.png"))


if __name__ == "__main__":
    main()
