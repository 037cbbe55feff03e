#!/usr/bin/env python3
"""Work-precision benchmark of the Niederer et al. 2011 slab (monodomain, ten Tusscher 2006 epi,
Rush-Larsen cell stage): activation time of P8 (the far corner) over a ladder of element type
(structured Tet4, the config's default, or Hex8) x dx (mesh.parameters.h, mm) x
electrophysiology.dt (ms), against the published 38.2 ms (dx 0.1-0.2, dt 0.005 ms) and against the
finest run of the ladder. Writes OUT/niederer.csv and OUT/niederer.png (P8 error against wall
time, log-log, one line per element and dx) and prints which run reaches 1 ms (and 5 %) of the
reference fastest.

  tools/bench/niederer.py [--quick] [--out DIR] [--exe build/poroheart]

Full: Tet4 dx in {0.5, 0.25, 0.2} x dt in {0.05, 0.02, 0.01, 0.005} ms (dx 0.2 takes minutes a run),
Hex8 dx in {0.5, 0.25, 0.2} at dt 0.01 ms; quick: Tet4 dx in {0.5, 0.25}, the dx = 0.25 runs only at
dt >= 0.02 ms (--quick-all-dt: all four), Hex8 dx 0.5 at dt 0.01 ms.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

PUBLISHED_P8_MS = 38.2
ALL_DT = [0.05, 0.02, 0.01, 0.005]
FULL = {("Tet4", 0.5): ALL_DT, ("Tet4", 0.25): ALL_DT, ("Tet4", 0.2): ALL_DT,
        ("Hex8", 0.5): [0.01], ("Hex8", 0.25): [0.01], ("Hex8", 0.2): [0.01]}
QUICK = {("Tet4", 0.5): ALL_DT, ("Tet4", 0.25): [0.05, 0.02], ("Hex8", 0.5): [0.01]}
TARGET_MS = 1.0


def run(exe, element, dx, dt_ms, out):
    rundir = os.path.join(out, "runs", f"niederer_{element}_dx{dx:g}_dt{dt_ms:g}")
    sets = [f"mesh.parameters.h={dx}", f"mesh.parameters.tetrahedra={int(element == 'Tet4')}",
            f"electrophysiology.dt={dt_ms * 1e-3!r}", "output.vtu=false"]
    res = common.run_poroheart(exe, common.config_path("niederer"), rundir, sets)
    s = res["summary"]
    if res["rc"] != 0 or not s:
        print(f"  {element} dx {dx} dt {dt_ms} ms: failed ({res['rc']}): {common.first_line(res['stderr'])}", flush=True)
        return None
    row = {"method": f"{element} dx {dx:g} mm", "element": element, "dx_mm": dx, "dt_ms": dt_ms, "cell_integrator": "rush_larsen"}
    row.update(common.metrics(s))
    t = s.get("timings", {})
    row["cell_stage_s"] = round(t.get("cell_stage", float("nan")), 3)
    row["ep_diffusion_s"] = round(t.get("ep_diffusion", float("nan")), 3)
    row["p8_ms"] = s["probes"]["activation_P8"] * 1e3
    row["p9_ms"] = s["probes"]["activation_P9"] * 1e3
    row["error_published_ms"] = abs(row["p8_ms"] - PUBLISHED_P8_MS)
    row["load_average"] = common.load_average()
    return row


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--quick-all-dt", action="store_true", help="with --quick: dx 0.25 at all four dt")
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_niederer"))
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    ladder = dict(QUICK) if a.quick else FULL
    if a.quick and a.quick_all_dt:
        ladder[("Tet4", 0.25)] = ALL_DT
    rows = []
    for (element, dx), dts in ladder.items():
        for dt in dts:
            r = run(a.exe, element, dx, dt, a.runs)
            if r:
                rows.append(r)
                print(f"  {element} dx {dx:4g} mm dt {dt:5g} ms: {r['dofs']:7d} dofs, wall {r['wall_time_s']:8.1f} s "
                      f"(cell {r['cell_stage_s']:.1f}, diffusion {r['ep_diffusion_s']:.1f}), P8 {r['p8_ms']:.2f} ms "
                      f"[load {r['load_average']}]", flush=True)
    if not rows:
        sys.exit("no run succeeded")
    finest = min((r for r in rows if r["element"] == "Tet4"), key=lambda r: (r["dx_mm"], r["dt_ms"]))
    for r in rows:
        r["error_finest_ms"] = abs(r["p8_ms"] - finest["p8_ms"])
        r["finest"] = f"Tet4 dx {finest['dx_mm']:g} dt {finest['dt_ms']:g}"
    common.write_csv(os.path.join(a.out, "niederer.csv"), rows)
    series = {}
    for r in rows:
        series.setdefault(r["method"], []).append((r["wall_time_s"], r["error_published_ms"], f"dt {r['dt_ms']:g}"))
    common.plot_work_precision(series, os.path.join(a.out, "niederer.png"),
                               f"Niederer slab: |P8 - {PUBLISHED_P8_MS}| ms against run time (labels: dt in ms)",
                               "|P8 activation - 38.2| (ms)", target=TARGET_MS, target_label="target 1 ms",
                               floor=1e-3, annotate=True)
    for key, name in (("error_published_ms", f"published {PUBLISHED_P8_MS} ms"),
                      ("error_finest_ms", f"finest run ({finest['p8_ms']:.2f} ms)")):
        for target in (TARGET_MS, 0.05 * PUBLISHED_P8_MS):
            _, (m, best) = common.fastest_to_target(rows, "method", key, target)
            if best:
                print(f"  within {target:.2g} ms of the {name}: fastest {best['method']} dt {best['dt_ms']:g} ms "
                      f"({best['wall_time_s']:.1f} s, P8 {best['p8_ms']:.2f})")
            else:
                print(f"  within {target:.2g} ms of the {name}: not reached by any run")
    print(f"wrote {a.out}/niederer.csv and niederer.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
