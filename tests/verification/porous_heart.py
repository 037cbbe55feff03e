#!/usr/bin/env python3
"""The porous heart scene on a coarse mesh: what the reference problem shows, checked.

  porous_heart.py EXE OUTDIR ROOT [--set KEY=VALUE ...]

Runs configs/porous_heart.yaml (coarse overrides below) and checks that
  - the ventricles contract following the activation: both cavities are smallest within 20 ms of
    sigma_a's peak and refill after it relaxes (back within a third of the drop). The seed's tissue
    is stiff (c1 = 4 MPa against sigma_0 = 400 kPa), so the volumes change by about 1 %: the drop
    must exceed 0.2 % (far above the solver tolerance, far below what the coarse mesh gives);
  - the fluid pressure does not simply follow the activation: its peak comes at a different time
    than sigma_a's, and after relaxation the wall sucks fluid back (pressure below zero somewhere);
  - the pressure peaks in the septum, whose boundaries are both impervious endocardia: the septum
    point's peak exceeds the free-wall point's (next to the drained epicardium), and at the peak
    the heart's highest pressure lies in the septum region (pressure_max over each region);
  - fluid mass is exchanged through the epicardium only (the stored fluid changes) and nothing
    non-finite appears;
  - the activation model is swapped by one --set (a prescribed twitch instead of the seed's ODE):
    the run builds no cell ODE stage, its tension follows the twitch, and the heart contracts.
"""
import csv
import json
import math
import os
import subprocess
import sys

from checks import report

COARSE = ["mesh.parameters.h=5", "time.dt=0.002", "output.every=50"]


def vtu_fields(run, rows):
    import xml.etree.ElementTree as ET
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    def sigma_at(t):
        return min(rows, key=lambda r: abs(r["time"] - t))["sigma_a"]
    # The output step with the largest active tension.
    last = max(ET.parse(os.path.join(run, "porous_heart.pvd")).getroot().iter("DataSet"),
               key=lambda d: sigma_at(float(d.get("timestep"))))
    t = float(last.get("timestep"))
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(run, last.get("file")))
    reader.Update()
    g = reader.GetOutput()
    have = {g.GetPointData().GetArrayName(i) for i in range(g.GetPointData().GetNumberOfArrays())}
    have |= {g.GetCellData().GetArrayName(i) for i in range(g.GetCellData().GetNumberOfArrays())}
    want = {"displacement [mm]", "pressure [kPa]", "porosity", "darcy_flux [mm/s]", "fiber", "active_tension [kPa]"}
    if not want <= have:
        return False, f" -- missing {sorted(want - have)}"
    Ta = vtk_to_numpy(g.GetCellData().GetArray("active_tension [kPa]"))
    sigma = sigma_at(t)
    ok = sigma > 0 and all(abs(v - sigma) <= 1e-6 * sigma for v in Ta)
    return ok, f" (t = {t:.3f} s: {Ta.min():.4f} .. {Ta.max():.4f} kPa, sigma_a {sigma:.4f})"


def main():
    exe, out, root = sys.argv[1:4]
    extra = [a.split("=", 1)[1] if a.startswith("--set=") else a for a in sys.argv[4:] if a != "--set"]
    os.makedirs(out, exist_ok=True)
    run = os.path.join(out, "porous_heart")
    cmd = [exe, "run", os.path.join(root, "configs", "porous_heart.yaml"), "-o", run, "--quiet", "--overwrite"]
    for s in COARSE + extra:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    if proc.returncode != 0:
        print(f"FAIL the porous heart run: exit {proc.returncode}: {proc.stderr.strip()}")
        print("0 passed, 1 failed")
        return 1
    with open(os.path.join(run, "probes.csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    t = [r["time"] for r in rows]
    peak_sigma = max(rows, key=lambda r: r["sigma_a"])
    checks = []
    for cav in ("lv_volume", "rv_volume"):
        v0 = rows[0][cav]
        vmin_row = min(rows, key=lambda r: r[cav])
        drop = v0 - vmin_row[cav]
        back = rows[-1][cav] - vmin_row[cav]
        checks.append((f"{cav}: {v0:.0f} -> {vmin_row[cav]:.0f} mm^3 ({100 * drop / v0:.2f} %) at t = {vmin_row['time']:.3f} s "
                       f"(sigma_a peaks at {peak_sigma['time']:.3f} s), back to {rows[-1][cav]:.0f} at the end",
                       drop > 0.002 * v0 and abs(vmin_row["time"] - peak_sigma["time"]) < 0.02 and back > drop / 3))
    peak_p = max(rows, key=lambda r: r["p_max"])
    checks.append((f"pressure peak {peak_p['p_max']:.3f} kPa at t = {peak_p['time']:.3f} s, sigma_a's at "
                   f"{peak_sigma['time']:.3f} s (not the same curve)",
                   abs(peak_p["time"] - peak_sigma["time"]) > 0.01))
    late_min = min(r["p_min"] for r in rows if r["time"] > peak_sigma["time"])
    checks.append((f"after the peak the relaxing wall draws fluid in: p_min {late_min:.3f} kPa < 0", late_min < 0.0))
    ps = max(r["p_septum"] for r in rows)
    pf = max(r["p_free_wall"] for r in rows)
    checks.append((f"the septum point's pressure peak {ps:.3f} kPa exceeds the free wall's {pf:.3f} kPa", ps > pf))
    # Over the regions (the septum is its own region of the mesh): the highest pressure of the
    # whole heart, at its peak time, is in the septum (the rest of the tissue's maximum for scale).
    sept, rest = peak_p["p_max_septum"], peak_p["p_max_rest"]
    checks.append((f"at the pressure peak the septum region's maximum {sept:.3f} kPa is the heart's "
                   f"({peak_p['p_max']:.3f} kPa); the rest of the tissue reaches {rest:.3f} kPa",
                   sept == peak_p["p_max"]))
    m0, m_min = rows[0]["fluid_mass"], min(r["fluid_mass"] for r in rows)
    checks.append((f"fluid leaves through the epicardium during contraction ({m0:.4e} -> {m_min:.4e} kg)",
                   m_min < m0 * (1 - 1e-4)))
    # The VTU series holds what the reference problem asks for; the active tension field is the
    # activation's (the same ODE in both regions: sigma_a everywhere), checked at its peak output.
    fields_ok, detail = vtu_fields(run, rows)
    checks.append(("the VTU series has displacement, pressure, porosity, Darcy flux, fibers and the active "
                   "tension (= sigma_a in every cell)" + detail, fields_ok))
    finite = all(math.isfinite(v) for r in rows for v in r.values())
    checks.append((f"{len(rows) - 1} steps, all probe values finite, status {s['status']}",
                   finite and s["status"] == "success" and t[-1] == 0.9))
    checks.append(("the scene built the activation, solid and Darcy stages and the pore pressure field",
                   s["stages"] == ["activation_ode", "solid_dynamic_theta+darcy_theta", "output"]
                   and "pore_pressure" in s["fields"]))
    # The same heart with another activation model, chosen on the command line only.
    swap = os.path.join(out, "twitch")
    config = os.path.join(root, "configs", "porous_heart.yaml")
    sets = [a for s_ in COARSE + ["time.t_end=0.3", "materials.0.activation={type: twitch_tension, T_peak: 300, "
                                  "t_peak: 0.3}"] for a in ("--set", s_)]
    cmd = [exe, "run", config, "-o", swap, "--quiet", "--overwrite"] + sets
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    ok = proc.returncode == 0
    if ok:
        with open(os.path.join(swap, "probes.csv")) as f:
            tw = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
        with open(os.path.join(swap, "summary.json")) as f:
            ts = json.load(f)
        ta_end = tw[-1]["sigma_a"]
        # `poroheart check` names the stages the run reported.
        check = subprocess.run([exe, "check", config] + sets, capture_output=True, text=True, timeout=600)
        ok = (ts["stages"][0] == "activation_prescribed" and abs(ta_end - 300.0) < 1e-9
              and tw[-1]["lv_volume"] < tw[0]["lv_volume"]
              and f"stages: {', '.join(ts['stages'])};" in check.stdout)
    checks.append(("activation swapped by --set (twitch_tension): prescribed stage (also in `poroheart check`), "
                   "Ta(0.3 s) = 300 kPa, the LV contracts" + ("" if proc.returncode == 0 else f" -- exit {proc.returncode}: {proc.stderr.strip()}"),
                   ok))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
