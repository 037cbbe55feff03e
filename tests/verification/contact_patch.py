#!/usr/bin/env python3
"""The contact patch test (configs/contact/patch_test.yaml, and patch_test_porous.yaml with the
lower square porous and drained at its sides): an elastic square pressed by a uniform pressure
q = 4 kPa onto another on non-matching meshes, frictionless, the sides free to slide. The exact
state is homogeneous in both squares with Cauchy sigma_yy = -q (drained: p = 0), so at every
slave node the contact pressure is q and the bodies touch without penetrating.
Checks, at the last output: every slave node is in contact, its contact pressure is q to 1e-8
(relative), no slave node lies inside the upper square beyond 1e-10 mm nor apart from it (from
the deformed coordinates: the vertical distance to the upper square's bottom polyline), and in
the porous run the pore pressure is zero to 1e-8 kPa.

  contact_patch.py EXE OUTDIR ROOT
"""
import glob
import os
import subprocess
import sys

import numpy as np

from checks import report

Q, L = 4.0, 10.0


def last_output(rundir):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(sorted(glob.glob(os.path.join(rundir, "*.vtu")))[-1])
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    arrays = {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}
    X = vtk_to_numpy(grid.GetPoints().GetData())
    region = vtk_to_numpy(grid.GetCellData().GetArray("region"))
    of = {1: np.zeros(len(X), dtype=bool), 2: np.zeros(len(X), dtype=bool)}
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        for k in range(ids.GetNumberOfIds()):
            of[int(region[c])][ids.GetId(k)] = True
    return X, arrays, of


def check(exe, out, root, config, porous):
    name = os.path.splitext(config)[0]
    rundir = os.path.join(out, name)
    p = subprocess.run([exe, "run", os.path.join(root, "configs", "contact", config), "-o", rundir, "--quiet",
                        "--overwrite"], capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        return [(f"{name}: the run ends (exit {p.returncode}: {p.stderr.strip()})", False)]
    X, a, of = last_output(rundir)
    x = X + a["displacement [mm]"]
    slave = of[1] & (np.abs(X[:, 1] - L) < 1e-9)  # the lower square's top
    master = of[2] & (np.abs(X[:, 1] - L) < 1e-9)  # the upper square's bottom
    lam, active = a["contact_pressure [kPa]"][slave], a["contact_active"][slave]
    order = np.argsort(x[master, 0])
    offset = x[slave, 1] - np.interp(x[slave, 0], x[master, 0][order], x[master, 1][order])
    checks = [
        (f"{name}: all {slave.sum()} slave nodes in contact", bool(np.all(active > 0))),
        (f"{name}: contact pressure q = {Q} at every slave node to 1e-8 (largest relative error "
         f"{np.max(np.abs(lam / Q - 1)):.2e})", bool(np.max(np.abs(lam / Q - 1)) <= 1e-8)),
        (f"{name}: the slave nodes on the master surface to 1e-10 mm (largest distance {np.max(np.abs(offset)):.2e})",
         bool(np.max(np.abs(offset)) <= 1e-10)),
    ]
    if porous:
        pmax = np.max(np.abs(a["pressure [kPa]"][of[1]]))
        checks.append((f"{name}: drained, the pore pressure zero to 1e-8 kPa (largest {pmax:.2e})", pmax <= 1e-8))
    return checks


def main():
    exe, out, root = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(out, exist_ok=True)
    return report(check(exe, out, root, "patch_test.yaml", False) + check(exe, out, root, "patch_test_porous.yaml", True))


if __name__ == "__main__":
    sys.exit(main())
