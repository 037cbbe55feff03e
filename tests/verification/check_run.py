#!/usr/bin/env python3
"""Runs poroheart on a config and checks the probes of its summary.json.

  check_run.py expect   EXE CONFIG OUT [--set k=v ...] --expect tip.z=4.17:0.02 ...
      each probe component must lie within the absolute tolerance of the value; --fewer A B and
      --summary KEY=VALUE check summary.json's counts and entries (A, B, KEY: a.b for entry b of a).
  check_run.py parallel EXE CONFIG OUT [--set k=v ...] --np 2 --rtol 1e-8
      runs on 1 and on N ranks; every probe component must agree to rtol (relative to
      the largest magnitude of that probe, so components near zero are compared fairly).
"""
import argparse
import json
import os
import subprocess
import sys

COMPONENTS = {"x": 0, "y": 1, "z": 2}


def summary_entry(s, key):
    """summary.json's entry KEY; a.b: entry b of entry a (mesh.cell_type, assemblies.jacobian)."""
    got = s
    for part in key.split("."):
        got = got.get(part) if isinstance(got, dict) else None
    return got


def run(exe, config, out, sets, np=1):
    cmd = [exe, "run", config, "-o", out, "--quiet", "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    if np > 1:
        cmd = ["mpirun", "-np", str(np)] + cmd
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=3000)
    if proc.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {proc.returncode}\n{proc.stdout}\n{proc.stderr}")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def last_output(out):
    """Reads the last dataset of OUT/*.pvd (a .vtu, or a .pvtu with one piece per rank) with VTK:
    the cell count and, per point and cell array, its smallest and largest value."""
    import glob
    import re
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    pvd = glob.glob(os.path.join(out, "*.pvd"))[0]
    files = re.findall(r'file="([^"]+)"', open(pvd).read())
    path = os.path.join(out, files[-1])
    reader = vtk.vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") else vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    ranges = {}
    for data in (grid.GetPointData(), grid.GetCellData()):
        for i in range(data.GetNumberOfArrays()):
            a = vtk_to_numpy(data.GetArray(i)).astype(float)
            ranges[data.GetArrayName(i)] = (float(a.min()), float(a.max()))
    return grid.GetNumberOfCells(), ranges


def probe_value(summary, name):
    probe, _, comp = name.partition(".")
    value = summary["probes"][probe]
    return value[COMPONENTS[comp]] if comp else value


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["expect", "parallel"])
    ap.add_argument("exe")
    ap.add_argument("config")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--fewer", nargs=2, action="append", default=[], metavar=("A", "B"),
                    help="summary.json's count A must be below its count B (e.g. factorisations newton_iterations)")
    ap.add_argument("--summary", action="append", default=[], metavar="KEY=VALUE",
                    help="summary.json's entry KEY must be VALUE (e.g. factorization=ldlt)")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--rtol", type=float, default=1e-8)
    a = ap.parse_args()

    if a.mode == "expect":
        s = run(a.exe, a.config, a.out, a.set)
        failed = 0
        for e in a.expect:
            name, _, rest = e.partition("=")
            ref, _, tol = rest.partition(":")
            got = probe_value(s, name)
            ok = abs(got - float(ref)) <= float(tol)
            failed += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {name} = {got:.6f} (reference {ref} +- {tol}); "
                  f"{s['dofs']['total']} dofs, {s['wall_time_s']:.1f} s")
        for smaller, larger in a.fewer:
            ok = summary_entry(s, smaller) < summary_entry(s, larger)
            failed += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {smaller} = {summary_entry(s, smaller)} < {larger} = "
                  f"{summary_entry(s, larger)}")
        for entry in a.summary:
            key, _, value = entry.partition("=")
            got = summary_entry(s, key)
            ok = str(got) == value
            failed += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {key} = {got} (expected {value})")
        print(f"{len(a.expect) + len(a.fewer) + len(a.summary) - failed} passed, {failed} failed")
        sys.exit(1 if failed else 0)

    serial = run(a.exe, a.config, a.out + "_np1", a.set)
    par = run(a.exe, a.config, a.out + f"_np{a.np}", a.set, a.np)
    if par["mpi_ranks"] != a.np:
        sys.exit(f"FAIL: the parallel run reports {par['mpi_ranks']} ranks")
    failed = checked = 0
    for name, v1 in serial["probes"].items():
        vn = par["probes"][name]
        v1 = v1 if isinstance(v1, list) else [v1]
        vn = vn if isinstance(vn, list) else [vn]
        scale = max(abs(x) for x in v1) or 1.0
        for i, (x, y) in enumerate(zip(v1, vn)):
            checked += 1
            rel = abs(x - y) / scale
            if rel > a.rtol:
                failed += 1
                print(f"FAIL {name}[{i}]: np=1 {x!r} vs np={a.np} {y!r} (relative {rel:.2e})")
    # The written fields: the pieces of all ranks together are the whole mesh, with the same values.
    (c1, r1), (cn, rn) = last_output(a.out + "_np1"), last_output(a.out + f"_np{a.np}")
    checked += 1
    bad = [k for k in r1 if k != "region" and (k not in rn or any(
        abs(x - y) > a.rtol * max(abs(r1[k][0]), abs(r1[k][1]), 1.0) for x, y in zip(r1[k], rn[k])))]
    # Fields are written on the scene's mesh, or with electrophysiology alone on the mesh it runs on.
    written = serial["mesh"] if "displacement" in serial["fields"] else serial.get("electrophysiology_mesh", serial["mesh"])
    if c1 != cn or c1 != written["cells"] or bad or set(r1) != set(rn):
        failed += 1
        print(f"FAIL output: np=1 has {c1} cells, np={a.np} {cn}; arrays that differ: {bad}")
    print(f"np=1 vs np={a.np}: {checked} probe components and the output fields compared, rtol {a.rtol}")
    print(f"{checked - failed} passed, {failed} failed")
    sys.exit(1 if failed or not checked else 0)


if __name__ == "__main__":
    main()
