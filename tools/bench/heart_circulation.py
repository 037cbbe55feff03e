#!/usr/bin/env python3
"""The biventricle in the closed-loop circulation (configs/heart_circulation.yaml, issue 21) and its
variants, each a run of poroheart with --set changes:
  - scene:          the config as shipped (soft incompressible tissue, the seed's activation law
                    repeated every 0.8 s, preload to 1.0 / 0.5 kPa), six beats (quick: two);
  - seed_tissue:    the seed's own tissue (Mooney-Rivlin c1 = 4000 kPa, volumetric penalty, sigma0 =
                    400 kPa, displacement formulation), two beats;
  - porous:         configs/porous_heart.yaml (Darcy perfusion: a pore pressure besides the cavity
                    pressures) with the same circulation, one beat;
  - electromechanics: configs/heart_circulation_electromechanics.yaml (the scene's tissue and
                    circulation; the monodomain drives the tension, stimulated after the preload), one beat.
Per run and beat it writes each ventricle's end-diastolic and end-systolic volume, stroke volume,
ejection fraction and peak pressure (tools/plot_pv.py's table), the blood volume's largest change
after the preload (relative: the closed loop's conservation), the LV volume's change during its
first isovolumic contraction (from the end of diastole to the step before the aortic valve opens),
Newton iterations and wall time; and the PV loops of the scene (PNG).

    tools/bench/heart_circulation.py [--quick] [--exe build/poroheart] [--out tools/bench/results]
                                     [--runs out/bench_heart_circulation]
"""
import argparse
import csv
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

T_HB = 0.8
CIRCULATION = ("circulation={model: {type: closed_loop_regazzoni, T_HB: 0.8}, cavities: {lv: {surface: lv_endo}, "
               "rv: {surface: rv_endo}}, preload: {duration: 0.1, pressures: {lv: 1.0, rv: 0.5}}}")
PROBES = ("probes=[{name: p_lv, type: circulation_state, state: p_lv}, {name: p_rv, type: circulation_state, state: p_rv}, "
          "{name: V_lv, type: cavity_volume, surface: lv_endo}, {name: V_rv, type: cavity_volume, surface: rv_endo}, "
          "{name: p_ar_sys, type: circulation_state, state: p_ar_sys}, {name: blood, type: blood_volume}]")
SEED_TISSUE = ["solid.formulation=displacement", "materials.0.activation.sigma0=400.0",
               "materials.0.tissue=[{type: mooney_rivlin_isochoric, c1: 4000.0, c2: 0.0}, {type: viscous, eta: 0.035}, "
               "{type: volumetric_penalty, eps: 1.0e4, gamma: 1.0}, {type: active_fiber_stress}]"]


def variants(quick):
    scene = os.path.join(common.ROOT, "configs", "heart_circulation.yaml")
    out = [("scene", scene, 2 if quick else 6, [])]
    if not quick:
        out += [("seed_tissue", scene, 2, SEED_TISSUE),
                ("porous", os.path.join(common.ROOT, "configs", "porous_heart.yaml"), 1,
                 [CIRCULATION, PROBES, "materials.0.activation.period=0.8"]),
                ("electromechanics", os.path.join(common.ROOT, "configs", "heart_circulation_electromechanics.yaml"), 1,
                 [])]
    return out


def read_probes(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def beat_rows(d, beats):
    """One row per beat and ventricle: EDV, ESV, SV, EF, peak pressure (mL, mmHg)."""
    rows = []
    for b in range(beats):
        idx = [i for i, t in enumerate(d["time"]) if b * T_HB - 1e-9 <= t <= (b + 1) * T_HB + 1e-9]
        for v in ("lv", "rv"):
            V = [d["V_" + v][i] / 1000.0 for i in idx]
            p = [d["p_" + v][i] / 0.1333224 for i in idx]
            edv, esv = max(V), min(V)
            rows.append({"beat": b + 1, "ventricle": v, "EDV_mL": round(edv, 3), "ESV_mL": round(esv, 3),
                         "SV_mL": round(edv - esv, 3), "EF_percent": round(100 * (edv - esv) / edv, 2),
                         "peak_p_mmHg": round(max(p), 2)})
    return rows


def isovolumic_change(d):
    """The LV volume's change (mm^3) over its first isovolumic contraction: from the end of
    diastole (the largest volume before the first ejection) to the step before the ejection
    (the first p_lv > p_ar_sys after the preload, where the aortic valve opens)."""
    t, p, V, par = d["time"], d["p_lv"], d["V_lv"], d["p_ar_sys"]
    after = [i for i in range(len(t)) if t[i] > 0.1]  # after the preload
    eject = next(i for i in after if p[i] > par[i])
    ed = max(range(after[0], eject), key=lambda i: V[i])
    window = V[ed:eject]
    return max(window) - min(window), t[ed], t[eject - 1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_heart_circulation"))
    a = ap.parse_args()
    common.make_heart_fibers(a.exe)
    os.makedirs(a.out, exist_ok=True)
    rows, runs = [], []
    for name, config, beats, sets in variants(a.quick):
        rundir = os.path.join(a.runs, name)
        run = common.run_poroheart(a.exe, config, rundir, sets + [f"time.t_end={beats * T_HB}", "output.vtu=false"])
        if run["rc"] != 0 or not run["summary"]:
            sys.exit(f"{name} failed: {common.first_line(run['stderr'])}")
        d = read_probes(os.path.join(rundir, "probes.csv"))
        blood = [b for t, b in zip(d["time"], d["blood"]) if t > 0.1]
        dv, t0, t1 = isovolumic_change(d)
        m = common.metrics(run["summary"])
        summary = {"variant": name, "beats": beats, "blood_drift_relative": f"{(max(blood) - min(blood)) / blood[0]:.2e}",
                   "isovolumic_dV_lv_mm3": f"{dv:.3e}", "isovolumic_window_s": f"{t0:.3f}-{t1:.3f}",
                   "dofs": m["dofs"], "steps": m["steps"], "newton_iterations": m["newton_iterations"],
                   "wall_time_s": m["wall_time_s"]}
        runs.append(summary)
        print(summary, flush=True)
        for r in beat_rows(d, beats):
            rows.append({"variant": name, **r})
        if name == "scene":
            subprocess.run([sys.executable, os.path.join(common.ROOT, "tools", "plot_pv.py"), rundir, "--period",
                            str(T_HB), "--out", os.path.join(a.out, "heart_circulation_pv")], check=True)
    for file, table in (("heart_circulation.csv", rows), ("heart_circulation_runs.csv", runs)):
        with open(os.path.join(a.out, file), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0]))
            w.writeheader()
            w.writerows(table)
    print("wrote", os.path.join(a.out, "heart_circulation.csv"), os.path.join(a.out, "heart_circulation_runs.csv"))


if __name__ == "__main__":
    main()
