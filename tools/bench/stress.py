#!/usr/bin/env python3
"""Numerical stability stress tests: the coarse porous heart and the Land P2 ellipsoid over
  dt in {0.1, 1, 5, 20} ms, theta in {0.5, 0.66, 1}, volumetric penalty eps in {1e2, 1e4, 1e6} kPa,
  load x {1, 2, 5} (the heart: contractility sigma_0; the passive P2 ellipsoid: its endocardial
  pressure, 10 kPa), and a distorted mesh (interior nodes moved by up to 20 % of h, mesh.perturb=0.2).

Every run must either finish (exit 0) or stop with the solver's clear exit-3 message; a crash,
another exit code, an exit 3 without a message, a NaN/inf in probes.csv or summary.json, a
fluid-mass balance broken by more than 1e-6 of the fluid mass, or energy created (more than 1 % of
the work done on the ellipsoid) is a FAIL. Recorded per run:
outcome, t reached, steps, step cuts, Newton iterations, wall time, the fluid-mass change (heart;
the epicardium is drained, so this is the exchange with the outside, not a conservation error),
the fluid-mass balance (heart: the largest |m(t) - m(0) + rho_f V_out(t)| / m(0) over the run,
V_out the volume that left through the epicardium, from the fluid_outflow probe: zero up to
Newton's tolerance when the discrete mass balance holds), the energy balance (ellipsoid: the
stored energy Psi (strain_energy probe) plus the kinetic energy K (kinetic_energy probe) against
the work of the endocardial pressure W = sum (p_n + p_n+1)/2 (V_n+1 - V_n), V the cavity volume
(the base ring is fixed, so the pressure does all the external work): (Psi + K - W) / W at the end,
negative where the time integration dissipates energy, positive where it creates energy; the heart
is left out: its active stress and Darcy flow do work that no probe measures), the end value of the watched probe
(LV volume / endocardial apex z) and the number of sign changes of its increments (a measure of spurious oscillation). The runs are
short (t_end below) to keep the matrix affordable:
  - heart: configs/porous_heart.yaml at h = 5 mm, t in [0, 0.3] s (the seed activation u(t) turns
    positive at t = 0.128 s and sigma_a rises towards its peak), except dt = 0.1 ms, which runs
    [0, 0.15] s (1500 steps; before 0.128 s a step is one residual check);
  - ellipsoid: configs/benchmarks/land_p2.yaml at h = 4 mm, with inertia (rho = 1e-6 kg/mm^3) so that
    theta and dt matter, the 10 kPa ramped over t in [0, 20] ms (dt = 20 ms: one step). The distorted
    ellipsoid runs at h = 2 mm: at h = 4 the 3 mm wall has no interior vertex, so mesh.perturb would
    move only Taylor-Hood mid-side nodes (and nothing of a Tet4 mesh). The eps rows
    use Tet4 + Guccione + volumetric_penalty (displacement formulation); the others Taylor-Hood.
The matrix is not the full product (216 runs per geometry): dt x theta at the default eps and load,
eps x load at dt = 5 ms, theta = 1, the distorted mesh at dt {5, 20} x theta {0.5, 1} (the ellipsoid
also with Tet4 + penalty: mesh.perturb moves Tet10 mid-side nodes independently, so its Taylor-Hood
cells become curved), and the worst corner (dt 20, theta 0.5, eps 1e6, load x 5, distorted).

  tools/bench/stress.py [--quick | --ctest] [--out DIR] [--runs DIR] [--exe build/poroheart]

--quick: a small corner (dt = 20 ms only); --ctest: a smaller one (under ~2 min), exits 1 on any FAIL.
Writes OUT/stress.csv (and prints the table).
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

DTS = [0.1, 1, 5, 20]
THETAS = [0.5, 0.66, 1.0]
EPS = [1e2, 1e4, 1e6]
LOADS = [1, 2, 5]
FLUID_DENSITY = 1.0e-6  # kg/mm^3, configs/porous_heart.yaml
# Every accepted step satisfies the discrete fluid balance to Newton's tolerance (rtol 1e-8 of a
# residual that the storage term dominates), so the accumulated imbalance stays far below this.
MASS_BALANCE_TOL = 1.0e-6
# No part of the ellipsoid is a source of energy and one-step-theta with theta >= 0.5 does not
# create energy: Psi + K above the pressure's work by more than the trapezoidal rule's error on
# the p-V path (of order 1e-3 here; its sign makes W an overestimate for the stiffening Guccione
# law) means the integration is unstable.
ENERGY_GAIN_TOL = 1.0e-2
BASE = {"dt": 5, "theta": 1.0, "eps": 1e4, "load": 1, "perturb": 0.0}

P2_TISSUE = "[{type: guccione_isochoric, C: 10.0, bf: 1.0, bt: 1.0, bfs: 1.0}, {type: volumetric_penalty, eps: %g, gamma: 1}]"


FIELDS = ["geometry", "mesh_h_mm", "dt_ms", "theta", "eps_kPa", "load_factor", "perturb", "outcome", "rc", "status", "t_end",
          "t_reached", "steps", "step_cuts", "newton_iterations", "wall_time_s", "nan", "watch", "watch_end",
          "oscillations", "fluid_mass_change_rel", "fluid_mass_min", "fluid_mass_balance_rel", "energy_balance_rel",
          "message", "load_average"]


def config_with_probes(name, probes, runs):
    """A copy (in RUNS) of the config NAME (porous_heart or land_p2) with the probe lines PROBES
    added: the scene itself leaves them out (fluid_outflow costs one residual assembly per step)."""
    src = os.path.join(common.ROOT, "configs", "porous_heart.yaml") if name == "porous_heart" else common.config_path(name)
    text = open(src).read()
    # The copy lives in RUNS: its relative files (the .geo, the DTI fiber volume) made absolute.
    text = text.replace("../../meshes/", "../meshes/").replace("../meshes/", f"{os.path.join(common.ROOT, 'meshes')}/")
    text = text.rstrip("\n") + "\n" + "".join(f"  - {p}\n" for p in probes)
    assert text.rstrip("\n").split("\n")[-1 - len(probes)].startswith("  - {name:"), "the probes must be the config's last block"
    os.makedirs(runs, exist_ok=True)
    path = os.path.join(runs, f"{name}_probes.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def sets_for(geom, c, runs):
    """(config, --set list) of one run; c: dt (ms), theta, eps (None: the default), load, perturb."""
    dt = c["dt"] * 1e-3
    if geom == "heart":
        t_end = 0.15 if c["dt"] < 1 else 0.3
        s = [config_with_probes("porous_heart", ["{name: fluid_outflow, type: fluid_outflow, surface: epi}"], runs),
             ["mesh.parameters.h=5", f"time.t_end={t_end}", f"time.dt={dt!r}", f"time.theta={c['theta']}",
              f"materials.0.activation.sigma0={400.0 * c['load']}", "output.vtu=false"]]
        if c["eps"] is not None:
            s[1].append(f"materials.0.tissue.2.eps={c['eps']:g}")
    else:
        s = [config_with_probes("land_p2", ["{name: strain_energy, type: strain_energy}",
                                            "{name: kinetic_energy, type: kinetic_energy}"], runs),
             [f"mesh.parameters.h={2 if c['perturb'] else 4}", "time.t_end=0.02", f"time.dt={dt!r}", f"time.theta={c['theta']}",
              "solid.dynamics=inertia", "materials.0.density=1e-6", f"boundary_conditions.1.value={10.0 * c['load']}",
              "output.vtu=false"]]
        if c["eps"] is not None:
            s[1] += ["mesh.order=1", "solid.formulation=displacement", f"materials.0.tissue={P2_TISSUE % c['eps']}"]
    if c["perturb"]:
        s[1] += [f"mesh.perturb={c['perturb']}", "mesh.seed=1"]
    return s


def case(dt=None, theta=None, eps="default", load=None, perturb=None, geom=None):
    c = dict(BASE)
    c.update({k: v for k, v in (("dt", dt), ("theta", theta), ("load", load), ("perturb", perturb)) if v is not None})
    c["eps"] = BASE["eps"] if eps == "default" else eps
    return c


def matrix(mode):
    """[(geom, case)]: the ellipsoid's default eps is None (Taylor-Hood, incompressible)."""
    out = []
    for geom in ("heart", "ellipsoid"):
        d_eps = 1e4 if geom == "heart" else None
        if mode == "ctest":
            cs = [case(dt=20, theta=0.5, eps=d_eps), case(dt=20, theta=1.0, eps=d_eps)]
            if geom == "heart":
                cs.append(case(dt=20, theta=0.5, eps=1e6, load=5, perturb=0.2))
            else:  # the distorted ellipsoid runs at h = 2 (slow with eps 1e6 and theta 0.5: apart)
                cs += [case(dt=20, theta=0.5, eps=1e6, load=5), case(dt=20, theta=1.0, eps=1e4, perturb=0.2)]
        elif mode == "quick":
            cs = [case(dt=20, theta=t, eps=d_eps) for t in (0.5, 1.0)]
            cs += [case(dt=20, theta=1.0, eps=1e6), case(dt=20, theta=1.0, eps=d_eps, load=5),
                   case(dt=20, theta=1.0, eps=d_eps, perturb=0.2)]
            if geom == "ellipsoid":
                cs += [case(dt=20, theta=1.0, eps=1e2), case(dt=20, theta=1.0, eps=1e4, perturb=0.2)]
        else:
            cs = [case(dt=dt, theta=t, eps=d_eps) for dt in DTS for t in THETAS]
            cs += [case(dt=5, theta=1.0, eps=e, load=l) for e in EPS for l in LOADS
                   if not (e == 1e4 and l == 1 and geom == "heart")]
            cs += [case(dt=dt, theta=t, eps=d_eps, perturb=0.2) for dt in (5, 20) for t in (0.5, 1.0)]
            if geom == "ellipsoid":  # the distorted mesh also with straight-sided Tet4 (+ penalty)
                cs += [case(dt=dt, theta=t, eps=1e4, perturb=0.2) for dt in (5, 20) for t in (0.5, 1.0)]
            cs.append(case(dt=20, theta=0.5, eps=1e6, load=5, perturb=0.2))
        out += [(geom, c) for c in cs]
    return out


def label(geom, c):
    e = "TH" if c["eps"] is None else f"eps{c['eps']:g}"
    return f"{geom}_dt{c['dt']:g}_th{c['theta']:g}_{e}_x{c['load']}" + ("_perturbed" if c["perturb"] else "")


def energy_balance(header, data, p_end, t_end):
    """(Psi + K - W) / W at the last step of an ellipsoid run (its pressure ramps linearly from 0 to
    p_end kPa over [0, t_end]); W (uJ = kPa mm^3) by the trapezoidal rule on the p-V path."""
    t, v = header.index("time"), header.index("cavity")
    work = 0.0
    for prev, r in zip(data, data[1:]):
        work += 0.5 * p_end * (prev[t] + r[t]) / t_end * (r[v] - prev[v])
    last = data[-1]
    stored = last[header.index("strain_energy")] + last[header.index("kinetic_energy")]
    return (stored - work) / work if work > 0 else float("nan")


def run_one(exe, geom, c, runs, timeout):
    config, sets = sets_for(geom, c, runs)
    name = label(geom, c)
    rundir = os.path.join(runs, name)
    res = common.run_poroheart(exe, config, rundir, sets, timeout=timeout)
    s = res["summary"] or {}
    row = {"geometry": geom, "dt_ms": c["dt"], "theta": c["theta"],
           "eps_kPa": "Taylor-Hood" if c["eps"] is None else f"{c['eps']:g}", "load_factor": c["load"],
           "perturb": c["perturb"], "rc": res["rc"], "status": s.get("status", ""),
           "message": (s.get("message") or "").replace("\n", " ")[:300]}
    t_end = float(next(x for x in sets if x.startswith("time.t_end=")).split("=")[1])
    row["t_end"] = t_end
    row["mesh_h_mm"] = float(next(x for x in sets if x.startswith("mesh.parameters.h=")).split("=")[1])
    row["t_reached"] = s.get("t_final", "")
    for k in ("steps", "step_cuts", "newton_iterations", "wall_time_s"):
        row[k] = s.get(k, "")
    nan = common.has_nan_json(s) or common.nan_in_probes(os.path.join(rundir, "probes.csv"))
    row["nan"] = nan
    header, data = common.read_probes_csv(os.path.join(rundir, "probes.csv"))
    watch = "lv_volume" if geom == "heart" else "apex_endo.z"
    if data and watch in header:
        i = header.index(watch)
        v = [r[i] for r in data]
        row["watch"] = watch
        row["watch_end"] = v[-1]
        inc = [b - a for a, b in zip(v, v[1:]) if abs(b - a) > 1e-12 * max(1.0, abs(b))]
        row["oscillations"] = sum(1 for a, b in zip(inc, inc[1:]) if a * b < 0)
    if data and "fluid_mass" in header:
        i = header.index("fluid_mass")
        m = [r[i] for r in data]
        row["fluid_mass_change_rel"] = (m[-1] - m[0]) / m[0] if m[0] else float("nan")
        row["fluid_mass_min"] = min(m)
        if "fluid_outflow" in header and m[0]:
            q, t = header.index("fluid_outflow"), header.index("time")
            out, worst = 0.0, 0.0
            for prev, r in zip(data, data[1:]):
                out += r[q] * (r[t] - prev[t])  # mm^3 left during the step
                worst = max(worst, abs(r[i] - m[0] + FLUID_DENSITY * out))
            row["fluid_mass_balance_rel"] = worst / m[0]
    if data and "strain_energy" in header and "kinetic_energy" in header:
        row["energy_balance_rel"] = energy_balance(header, data, 10.0 * c["load"], t_end)
    if row.get("fluid_mass_balance_rel", 0.0) > MASS_BALANCE_TOL:
        row["outcome"] = "FAIL"
        row["message"] = (f"fluid mass balance broken: |m - m0 + rho_f V_out| / m0 = "
                          f"{row['fluid_mass_balance_rel']:.3g} > {MASS_BALANCE_TOL:g}")
    elif row.get("energy_balance_rel", 0.0) > ENERGY_GAIN_TOL:
        row["outcome"] = "FAIL"
        row["message"] = (f"energy created: (Psi + K - W) / W = {row['energy_balance_rel']:.3g} > {ENERGY_GAIN_TOL:g}")
    elif res["rc"] == 0 and not nan and s.get("status") == "success":
        row["outcome"] = "finished"
    elif res["rc"] == 3 and not nan and (row["message"] or res["stderr"].strip()):
        row["outcome"] = "stopped (exit 3)"
        if not row["message"]:
            row["message"] = common.first_line(res["stderr"])
    else:
        row["outcome"] = "FAIL"
        why = "NaN/inf in the output" if nan else f"exit {res['rc']}"
        if res["rc"] == "timeout":
            row["outcome"] = "FAIL (timeout)"
            if data:  # no summary.json from a killed run: what probes.csv says
                row["t_reached"], row["steps"] = data[-1][0], len(data) - 1
                dts = [b[0] - a[0] for a, b in zip(data[-10:], data[-9:])]
                why = (f"killed after {timeout:g} s at t = {data[-1][0]:.6g} with the last steps dt ~ "
                       f"{min(dts) if dts else float('nan'):.2g} s (step collapse: neither finished nor stopped)")
        row["message"] = (why + ": " + (row["message"] or common.first_line(res["stderr"])))[:300]
    row["load_average"] = common.load_average()
    return row


def energy_text(row):
    e = row.get("energy_balance_rel")
    return f" energy {e:+.2e}" if isinstance(e, float) else ""


def main():
    ap = argparse.ArgumentParser()
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--quick", action="store_true")
    g.add_argument("--ctest", action="store_true")
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_stress"))
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--timeout", type=float, default=1800, help="seconds per run")
    ap.add_argument("--only", default="", help="heart or ellipsoid")
    a = ap.parse_args()
    mode = "ctest" if a.ctest else "quick" if a.quick else "full"
    if a.only != "ellipsoid":
        common.make_heart_fibers(a.exe)  # the heart config's DTI fiber volume
    rows = []
    for geom, c in matrix(mode):
        if a.only and geom != a.only:
            continue
        r = run_one(a.exe, geom, c, a.runs, a.timeout)
        rows.append(r)
        print(f"  {label(geom, c):45s} {r['outcome']:17s} t {r['t_reached']}/{r['t_end']} steps {r['steps']} "
              f"cuts {r['step_cuts']} newton {r['newton_iterations']} wall {r['wall_time_s']} s "
              f"osc {r.get('oscillations', '')}{energy_text(r)} {r['message'][:120]}", flush=True)
        if mode != "ctest":  # after every run, so that a stopped suite keeps what it has
            common.write_csv(os.path.join(a.out, "stress.csv"), rows, FIELDS)
    if mode != "ctest":
        print(f"wrote {a.out}/stress.csv")
    fails = [r for r in rows if r["outcome"].startswith("FAIL")]
    print(f"{len(rows)} runs: {sum(r['outcome'] == 'finished' for r in rows)} finished, "
          f"{sum(r['outcome'].startswith('stopped') for r in rows)} stopped with exit 3, {len(fails)} FAIL")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
