#!/usr/bin/env python3
"""The unloaded reference of the heart (configs/heart_circulation_electromechanics.yaml at h = 5,
to 20 ms after the preload): the mesh is the biventricle as imaged at end-diastole, under the
preload's pressures (LV 1.0, RV 0.5 kPa at 0.1 s). Two runs:
  - imaged: unloading.tolerance = 1e9, so that the fixed point stops at once and the run starts
    from the imaged mesh (the heart as if the image were stress-free);
  - unloaded: the config's unloading (Sellier's fixed point with Aitken's relaxation, 1e-3 mm).
Checks: the unloading converges; the unloaded cavities are smaller than the imaged ones; at the
end of the preload the unloaded run's nodes are back on the imaged mesh's (the fields written
at 0.1 s against the imaged run's mesh) and its cavity volumes on the imaged volumes (the
imaged run's at t = 0), far closer than the imaged run, which the preload inflates beyond them;
the unloaded run's fibres (cell frames of its reference), carried forward by the deformation
gradient of its displacement at 0.1 s (computed here from the written fields), point along the
imaged run's to less than half their turn: the pull-back undone, to the jump of F between cells.

  heart_unloading.py EXE OUTDIR ROOT
"""
import csv
import json
import os
import subprocess
import sys

import numpy as np

from checks import report, vtu_points

LOAD_TIME, TOLERANCE = 0.1, 1e-3
SETS = ["mesh.parameters.h=5", "time.t_end=0.12", "output.every=100", "output.fields=[displacement, fibers]"]


def run(exe, root, out, sets):
    cmd = [exe, "run", os.path.join(root, "configs", "heart_circulation_electromechanics.yaml"), "-o", out,
           "--quiet", "--overwrite"]
    for s in SETS + sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    if p.returncode != 0:
        print(f"FAIL {out}: exit {p.returncode}: {p.stderr.strip()}")
        print("0 passed, 1 failed")
        sys.exit(1)
    with open(os.path.join(out, "probes.csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    with open(os.path.join(out, "summary.json")) as f:
        return rows, json.load(f)


def points(out, step):
    """The reference points and the displacement of the fields written at `step` (one rank)."""
    return vtu_points(os.path.join(out, f"heart_circulation_electromechanics_{step:06d}.vtu"), "displacement [mm]")


def fibres(out, step):
    """The reference points, displacement, tetrahedra and cell fibres of the fields written at `step`."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(out, f"heart_circulation_electromechanics_{step:06d}.vtu"))
    reader.Update()
    g = reader.GetOutput()
    return (vtk_to_numpy(g.GetPoints().GetData()).astype(float),
            vtk_to_numpy(g.GetPointData().GetArray("displacement [mm]")).astype(float),
            vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 4),
            vtk_to_numpy(g.GetCellData().GetArray("fiber")).astype(float))


def angles_deg(a, b):
    return np.degrees(np.arccos(np.clip(np.abs(np.sum(a * b, axis=1)), 0.0, 1.0)))


def pushed_forward(X, u, tets, f0):
    """F f0 / |F f0| per tetrahedron, F = dx/dX of its corners (P1)."""
    dX = np.stack([X[tets[:, k]] - X[tets[:, 0]] for k in (1, 2, 3)], axis=2)
    x = X + u
    dx = np.stack([x[tets[:, k]] - x[tets[:, 0]] for k in (1, 2, 3)], axis=2)
    F = dx @ np.linalg.inv(dX)
    g = np.einsum("cij,cj->ci", F, f0)
    return g / np.linalg.norm(g, axis=1)[:, None]


def at(rows, t):
    return min(rows, key=lambda r: abs(r["time"] - t))


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    imaged_dir, unloaded_dir = os.path.join(out, "imaged"), os.path.join(out, "unloaded")
    imaged, _ = run(exe, root, imaged_dir, ["unloading.tolerance=1e9"])
    unloaded, s = run(exe, root, unloaded_dir, [])
    u = s["unloading"]
    step = round(LOAD_TIME / 0.001)
    x_img, _ = points(imaged_dir, 0)
    X, d = points(unloaded_dir, step)
    X0, _ = points(unloaded_dir, 0)
    distance = float(np.max(np.linalg.norm(X + d - x_img, axis=1)))
    shift = float(np.max(np.linalg.norm(X0 - x_img, axis=1)))
    checks = [(f"the unloading converges in {u['iterations']} iterations ({u['wall_time_s']:.1f} s): the distances "
               f"{', '.join(f'{x:.2e}' for x in u['distances_mm'])} mm, the last <= {TOLERANCE:g} mm",
               u["distances_mm"][-1] <= TOLERANCE < u["distances_mm"][0])]
    checks.append((f"at t = {LOAD_TIME} s the unloaded heart's nodes are {distance:.2e} mm from the imaged mesh's "
                   f"(<= {TOLERANCE:g} mm; the unloaded reference lies up to {shift:.3f} mm from it)",
                   distance <= TOLERANCE < shift))
    for v in ("V_lv", "V_rv"):
        v_img = imaged[0][v]
        v_unloaded, v_end, v_naive = unloaded[0][v], at(unloaded, LOAD_TIME)[v], at(imaged, LOAD_TIME)[v]
        err, naive = abs(v_end - v_img) / v_img, abs(v_naive - v_img) / v_img
        checks.append((f"{v}: imaged {v_img:.1f} mm^3; unloaded {v_unloaded:.1f}; inflated back at {LOAD_TIME} s to "
                       f"{v_end:.1f} (relative {err:.1e}), where the imaged mesh inflates to {v_naive:.1f} "
                       f"({naive:.1e}): <= 1e-4 and < naive / 20",
                       v_unloaded < v_img and err <= 1e-4 and err < naive / 20))
    _, _, _, f_img = fibres(imaged_dir, 0)
    X, d, tets, f0 = fibres(unloaded_dir, step)
    turn, back = angles_deg(f0, f_img), angles_deg(pushed_forward(X, d, tets, f0), f_img)
    # Node frames are pulled back with the volume-weighted mean F of their cells, the cells' frames
    # here pushed forward with each cell's own F: they differ by the jump of F between P1 cells
    # (less on finer meshes). Without the pull-back what is left would be the turn itself; pulled
    # back the wrong way, twice it.
    m_turn, m_back = np.median(turn), np.median(back)
    checks.append((f"fibres pulled back: the reference's turn from the imaged ones by {m_turn:.3f} deg (median; 90 % "
                   f"below {np.percentile(turn, 90):.3f}; summary's largest node turn {u['fiber_rotation_deg']:.2f}); "
                   f"carried forward by F at {LOAD_TIME} s they point along the imaged ones to {m_back:.3f} deg (90 % "
                   f"below {np.percentile(back, 90):.3f}): median < half the turn",
                   m_back < 0.5 * m_turn and u["fiber_rotation_deg"] > 0))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
