#!/usr/bin/env python3
"""Pressure-volume loops of a heart run in a circulation (configs/heart_circulation.yaml): reads
its probes.csv (columns p_lv, V_lv, p_rv, V_rv: the circulation_state and cavity_volume probes),
draws each ventricle's loop, every beat, the last one bold (PNG), and writes the table of the
last beat: end-diastolic and end-systolic volume (the largest and smallest volume of the beat),
stroke volume, ejection fraction and peak pressure, in mL and mmHg.

  /usr/bin/python3 tools/plot_pv.py RUN_DIR [--period 0.8] [--out PREFIX] [--ventricles lv rv]

Writes PREFIX.png and PREFIX.md (default: RUN_DIR/pv_loops).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MMHG = 0.1333224  # kPa
ML = 1000.0       # mm^3


def read(run_dir):
    with open(os.path.join(run_dir, "probes.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def last_beat(t, period):
    n = int(t[-1] / period + 1e-9)
    start = (n - 1) * period if abs(t[-1] - n * period) < 1e-6 else n * period
    return [i for i, ti in enumerate(t) if ti >= start - 1e-9]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--period", type=float, default=0.8, help="heartbeat period (s)")
    ap.add_argument("--out", help="output prefix (default RUN_DIR/pv_loops)")
    ap.add_argument("--ventricles", nargs="+", default=["lv", "rv"])
    a = ap.parse_args()
    data = read(a.run_dir)
    t = data["time"]
    out = a.out or os.path.join(a.run_dir, "pv_loops")
    beat = last_beat(t, a.period)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    lines = ["| ventricle | EDV (mL) | ESV (mL) | SV (mL) | EF (%) | peak p (mmHg) |", "|---|---|---|---|---|---|"]
    for v, colour in zip(a.ventricles, ["tab:red", "tab:blue", "tab:green"]):
        p = [x / MMHG for x in data["p_" + v]]
        V = [x / ML for x in data["V_" + v]]
        ax.plot(V, p, color=colour, lw=0.6, alpha=0.4)
        ax.plot([V[i] for i in beat], [p[i] for i in beat], color=colour, lw=2, label=v.upper())
        edv, esv = max(V[i] for i in beat), min(V[i] for i in beat)
        lines.append(f"| {v.upper()} | {edv:.2f} | {esv:.2f} | {edv - esv:.2f} | {100 * (edv - esv) / edv:.1f} | "
                     f"{max(p[i] for i in beat):.1f} |")
    ax.set_xlabel("volume (mL)")
    ax.set_ylabel("pressure (mmHg)")
    ax.set_title(f"{os.path.basename(os.path.normpath(a.run_dir))}: last beat of {t[-1]:.2f} s bold")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=120)
    table = "\n".join(lines) + "\n"
    with open(out + ".md", "w") as f:
        f.write(f"Last beat ({t[beat[0]]:.3f} to {t[-1]:.3f} s) of {a.run_dir}\n\n" + table)
    print(table, end="")
    print(f"wrote {out}.png, {out}.md")


if __name__ == "__main__":
    main()
