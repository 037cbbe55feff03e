#!/usr/bin/env python3
"""The mesh-tying patch tests (seed §5.1.3.1; configs/mesh_tying/): two blocks meshed on their own,
non-matching on the interface, tied by dual mortar, under a uniform load q = 4 with p = 1 on the
fluid boundaries. The exact solution is homogeneous in each block:
  total stress sigma_vv = -4 (v the vertical axis) in every cell of both blocks,
  p = 1 at every node of the porous blocks (so sigma_s,vv = sigma_vv + p = -3 there),
  u linear in each block (a least-squares fit of u = a + B X leaves nothing),
  the interface traction (the multiplier) -4 along v at every slave node.
A mortar method passes the patch test to round-off: the checks are at 1e-10 relative. Each case
runs on Hex8/Quad4 and on Tet4/Tri3, and the 3D solid–porous case on two ranks and with each
body from its own mesh file too.

Then the tie on matching meshes against one conforming mesh of both blocks (both porous, the pore
pressure tied, a non-uniform shear and compression from the top and three time steps): the tied
solution must equal the conforming one to 1e-10 (its mortar projection is the identity).

  mesh_tying_patch.py EXE OUTDIR ROOT
"""
import glob
import os
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLPUnstructuredGridReader

from checks import report

TOL = 1e-10


def run(exe, cfg, out, sets, np_=1):
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [exe, "run", cfg, "-o", out, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    if np_ > 1:
        cmd = ["mpirun", "-np", str(np_)] + cmd
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        print(f"FAIL {' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
        print("0 passed, 1 failed")
        sys.exit(1)


def last_fields(out):
    """The last output step: points, point arrays and cell arrays, by name (without units)."""
    files = sorted(glob.glob(os.path.join(out, "*.pvtu"))) or sorted(glob.glob(os.path.join(out, "*.vtu")))
    f = files[-1]
    r = vtkXMLPUnstructuredGridReader() if f.endswith(".pvtu") else vtkXMLUnstructuredGridReader()
    r.SetFileName(f)
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData())
    point = {g.GetPointData().GetArrayName(i).split(" [")[0]: vtk_to_numpy(g.GetPointData().GetArray(i))
             for i in range(g.GetPointData().GetNumberOfArrays())}
    cell = {g.GetCellData().GetArrayName(i).split(" [")[0]: vtk_to_numpy(g.GetCellData().GetArray(i))
            for i in range(g.GetCellData().GetNumberOfArrays())}
    body_of_point = np.zeros(len(pts), dtype=int)
    for c in range(g.GetNumberOfCells()):
        ids = g.GetCell(c).GetPointIds()
        for k in range(ids.GetNumberOfIds()):
            body_of_point[ids.GetId(k)] = cell["region"][c]
    return pts, point, cell, body_of_point


def patch_checks(label, out, dim, porous_bodies, slave_body):
    pts, point, cell, body = last_fields(out)
    v = dim - 1  # the vertical axis
    sigma = cell["cauchy_stress"].reshape(-1, 3, 3)[:, v, v]
    checks = [(f"{label}: total stress sigma_vv = -4 in every cell: max |sigma_vv + 4| / 4 = "
               f"{np.abs(sigma + 4).max() / 4:.2e}", np.abs(sigma + 4).max() / 4 <= TOL)]
    porous = np.isin(body, porous_bodies)
    p = point["pressure"][porous]
    checks.append((f"{label}: p = 1 at every porous node: max |p - 1| = {np.abs(p - 1).max():.2e}",
                   np.abs(p - 1).max() <= TOL))
    u = point["displacement"][:, :dim]
    scale = np.abs(u).max()
    worst = 0.0
    for b in np.unique(body):
        X = np.hstack([np.ones((np.sum(body == b), 1)), pts[body == b, :dim]])
        coef, *_ = np.linalg.lstsq(X, u[body == b], rcond=None)
        worst = max(worst, np.abs(X @ coef - u[body == b]).max() / scale)
    checks.append((f"{label}: u linear in each block: max misfit / max |u| = {worst:.2e}", worst <= TOL))
    t = point["interface_traction"][:, v]
    on_slave = (body == slave_body) & (np.abs(pts[:, v] - 10.0) < 1e-9)
    err = np.abs(t[on_slave] + 4).max() / 4
    checks.append((f"{label}: interface traction -4 at the {on_slave.sum()} slave nodes: max error / 4 = {err:.2e}",
                   err <= TOL))
    return checks


def matched_checks(exe, root, out):
    """Both blocks porous, 4^3 Hex8 each: tied (matching nodes) against one conforming mesh."""
    cfg = os.path.join(root, "configs/mesh_tying/porous_porous_patch.yaml")
    common = ["mesh.parameters.nl=4", "mesh.parameters.nu=4", "time.t_end=3", "time.dt=1",
              "boundary_conditions.5={surface: upper_top, type: dirichlet, components: [x, y, z], value: [0.5, 0.2, -1.0]}",
              "output.fields=[displacement, pressure, region]"]
    run(exe, cfg, os.path.join(out, "tied"), common)
    run(exe, cfg, os.path.join(out, "conforming"), common + ["mesh.parameters.conforming=1", "interfaces=[]"])
    pts_t, pt_t, _, _ = last_fields(os.path.join(out, "tied"))
    pts_c, pt_c, _, _ = last_fields(os.path.join(out, "conforming"))
    index = {tuple(np.round(x, 9)): i for i, x in enumerate(pts_c)}
    du = dp = 0.0
    for i, x in enumerate(pts_t):
        j = index[tuple(np.round(x, 9))]
        du = max(du, np.abs(pt_t["displacement"][i] - pt_c["displacement"][j]).max())
        dp = max(dp, abs(pt_t["pressure"][i] - pt_c["pressure"][j]))
    su, sp = np.abs(pt_c["displacement"]).max(), np.abs(pt_c["pressure"]).max()
    return [(f"matching meshes, tied = conforming: max |du| / max |u| = {du / su:.2e}, "
             f"max |dp| / max |p| = {dp / sp:.2e}", du / su <= TOL and dp / sp <= TOL)]


def main():
    exe, out, root = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(out, exist_ok=True)
    cfgs = os.path.join(root, "configs/mesh_tying")
    checks = []
    for name, dim, porous, cells in (("patch_test_3d", 3, [1], ("hex", "Hex8", "Tet4")),
                                     ("patch_test_2d", 2, [1], ("quad", "Quad4", "Tri3")),
                                     ("porous_porous_patch", 3, [1, 2], ("hex", "Hex8", "Tet4"))):
        for flag, cell in ((1, cells[1]), (0, cells[2])):
            o = os.path.join(out, f"{name}_{cell}")
            run(exe, os.path.join(cfgs, name + ".yaml"), o, [f"mesh.parameters.{cells[0]}={flag}"])
            checks += patch_checks(f"{name} {cell}", o, dim, porous, 1)
    o = os.path.join(out, "patch_test_3d_two_meshes")  # each body from its own mesh file
    run(exe, os.path.join(cfgs, "patch_test_3d_two_meshes.yaml"), o, [])
    checks += patch_checks("patch_test_3d from two meshes", o, 3, [1], 1)
    o = os.path.join(out, "patch_test_3d_np2")
    run(exe, os.path.join(cfgs, "patch_test_3d.yaml"), o, [], np_=2)
    checks += patch_checks("patch_test_3d Hex8 np=2", o, 3, [1], 1)
    checks += matched_checks(exe, root, out)
    sys.exit(report(checks))


if __name__ == "__main__":
    main()
