#!/usr/bin/env python3
"""The porous heart's fibers through the DTI import path: LDRB -> synthetic DTI -> `fibers: {dti: ...}`.

  heart_dti.py EXE OUTDIR ROOT

Meshes the idealised biventricle (meshes/biventricle.geo, h = 5 mm, Tet4: 3700 cells, through a
check of configs/porous_heart.yaml), writes its LDRB fibers (+60 / -60 deg), turns them into a
DTI volume with tools/make_heart_dti.py (1 mm voxels on a grid rotated by (10, 20, 5) deg and
shifted by (0.3, -0.2, 0.1) mm, 5 % symmetric tensor noise, eigenvalues 1.7/0.5/0.3e-3 mm^2/s,
mask one voxel beyond the mesh), imports it back with `poroheart fibers MESH --from
X_tensor.nii.gz fa=X_FA.nii.gz fa_min=0.1`, and checks
  - every node finds valid voxels (0 filled): the mask covers the mesh;
  - the mean angle acos|f_ldrb . f_dti| over the nodes is < 1.6 deg, the largest < 8 deg;
  - the same image misregistered by one voxel (1 mm along x, through `transform`) exceeds the
    mean bound: the check can fail for a geometric error of the import;
  - the porous heart scene validates with `--set 'fibers={dti: ..., fa: ..., fa_min: 0.1}'`;
  - the scene as configured loads its default volume meshes/generated/heart_dti_*.nii.gz (made by
    tools/make_heart_fibers.sh, the ctest fixture heart_dti_volume), and that volume covers this
    mesh too (0 filled), although it was made from the h = 1.6 mesh.

The bound. Two independent errors add in quadrature:
  noise: the off-diagonal noise has std sigma = 0.05 MD / sqrt(2) (MD = 0.833e-3); first-order
    perturbation turns the principal eigenvector by sigma / (l1 - l2) = 1.40 deg towards the
    sheet and sigma / (l1 - l3) = 1.21 deg towards the normal in one voxel. The importer's
    log-Euclidean average of 8 voxels with trilinear weights w has std factor
    sqrt(E sum w^2) = sqrt((2/3)^3) = 0.544, i.e. 0.76 and 0.66 deg; the mean of the
    resulting angle is about 1.25 sqrt((0.76^2 + 0.66^2) / 2) = 0.89 deg.
  interpolation: the voxels hold the P1 interpolation of the node structure tensors; trilinear
    (log-Euclidean) sampling reproduces a linear field, so the error at a node comes from the
    change of gradient between the cells its 8-voxel stencil (<= 0.87 mm away) reaches and from
    the padded voxels outside the surface. The LDRB helix turns 120 deg over the 5-8 mm walls
    (median 16 deg/mm at the nodes), and the error is first order in the voxel size: measured
    0.91 deg mean without noise at 1 mm voxels, 0.42 deg at 0.5 mm (h = 4: 1.18 and 0.54 deg).
  Together sqrt(0.89^2 + 0.91^2) = 1.27 deg; measured 1.29-1.31 deg for seeds 1-4 (largest
  3.8-5.3 deg). The bound 1.6 deg leaves 20 % for mesher/platform differences; a misregistration
  of 0.5 mm already gives 1.74 deg, 1 mm 2.8 deg (largest 12.8 deg).
"""
import os
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

from checks import report, run_poroheart

MEAN_BOUND, MAX_BOUND = 1.6, 8.0


def load_fibers(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    return vtk_to_numpy(g.GetPoints().GetData()), vtk_to_numpy(g.GetPointData().GetArray("fiber")).astype(float)


def angle_error(ref, other):
    """Mean and largest axial angle (deg) between the node fibers of two VTUs on the same mesh."""
    X, a = load_fibers(ref)
    Y, b = load_fibers(other)
    if X.shape != Y.shape or not np.allclose(X, Y):
        return float("inf"), float("inf")
    a /= np.linalg.norm(a, axis=1, keepdims=True)
    b /= np.linalg.norm(b, axis=1, keepdims=True)
    e = np.degrees(np.arccos(np.clip(np.abs((a * b).sum(axis=1)), 0.0, 1.0)))
    return float(e.mean()), float(e.max())


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    scene = os.path.join(root, "configs", "porous_heart.yaml")
    mesh = os.path.join(out, "biventricle_h5.msh")

    def run(*args):
        return run_poroheart(exe, *args)

    # The mesh: the scene meshes the .geo at h = 5 (cached in meshes/generated), copied here.
    default_log = run("check", scene, "--set", "mesh.parameters.h=5")
    shutil.copy(os.path.join(root, "meshes", "generated", "biventricle_h5_o1.msh"), mesh)

    ldrb = os.path.join(out, "ldrb.vtu")
    run("fibers", mesh, "--from", "ldrb", "endo=[lv_endo,rv_endo]", "epi=epi", "base=base", "alpha_endo=60",
        "alpha_epi=-60", "-o", ldrb)

    prefix = os.path.join(out, "heart_dti")
    p = subprocess.run(["/usr/bin/python3", os.path.join(root, "tools", "make_heart_dti.py"), ldrb, "--out", prefix,
                        "--spacing", "1", "--noise", "0.05", "--seed", "1", "--rotation", "10", "20", "5",
                        "--shift", "0.3", "-0.2", "0.1"], capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        print(f"FAIL make_heart_dti.py: exit {p.returncode}: {p.stderr.strip()}")
        print("0 passed, 1 failed")
        return 1
    tensor, fa = prefix + "_tensor.nii.gz", prefix + "_FA.nii.gz"
    checks = [("make_heart_dti.py wrote the tensor, FA and V1 images",
               all(os.path.isfile(prefix + s) for s in ("_tensor.nii.gz", "_FA.nii.gz", "_V1.nii.gz")))]

    back = os.path.join(out, "dti.vtu")
    log = run("fibers", mesh, "--from", tensor, f"fa={fa}", "fa_min=0.1", "-o", back)
    checks.append(("DTI import: every node finds valid voxels (0 filled)", " 0 filled" in log))
    mean, worst = angle_error(ldrb, back)
    checks.append((f"DTI (1 mm voxels, 5 % noise) vs LDRB: mean fiber angle {mean:.2f} deg < {MEAN_BOUND}, "
                   f"largest {worst:.2f} < {MAX_BOUND}", mean < MEAN_BOUND and worst < MAX_BOUND))

    shifted = os.path.join(out, "dti_misregistered.vtu")
    run("fibers", mesh, "--from", tensor, f"fa={fa}", "fa_min=0.1", "transform=[1,0,0,1, 0,1,0,0, 0,0,1,0, 0,0,0,1]",
        "-o", shifted)
    mean_s, worst_s = angle_error(ldrb, shifted)
    checks.append((f"control: misregistered by 1 mm the mean angle {mean_s:.2f} deg exceeds the bound {MEAN_BOUND}",
                   mean_s > MEAN_BOUND))

    log = run("check", scene, "--set", "mesh.parameters.h=5", "--set",
              f"fibers={{dti: {tensor}, fa: {fa}, fa_min: 0.1}}")
    checks.append(("the porous heart scene validates with fibers: {dti: heart_dti_tensor.nii.gz, fa: ..., "
                   "fa_min: 0.1}", "valid" in log and "DTI tensor image" in log))

    # The scene's default fibers: the volume of tools/make_heart_fibers.sh.
    default = os.path.join(root, "meshes", "generated", "heart_dti")
    checks.append(("the scene as configured loads meshes/generated/heart_dti_tensor.nii.gz (tools/make_heart_fibers.sh)",
                   "heart_dti_tensor.nii.gz" in default_log and "DTI tensor image" in default_log))
    log = run("fibers", mesh, "--from", default + "_tensor.nii.gz", f"fa={default}_FA.nii.gz", "fa_min=0.1", "-o",
              os.path.join(out, "default_dti.vtu"))
    checks.append(("the default volume covers the h = 5 mesh: every node finds valid voxels (0 filled)",
                   " 0 filled" in log))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
