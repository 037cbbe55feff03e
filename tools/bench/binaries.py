#!/usr/bin/env python3
"""Old binary against new binary on the same machine, in one benchmark run (issue 16: a refactor
must not make the engine slower). Runs each case with each binary, alternating (old, new, old,
new, ...), one process at a time, and records summary.json's wall time, Newton iterations and
assembly / solve times, and whether the probes agree (largest difference of a final probe value, relative to
that probe's largest component).

    tools/bench/binaries.py OLD_EXE NEW_EXE [--repeats N] [--out tools/bench/results/binaries]
                            [--cases porous_heart_quick,land_p2_h1.4]

Cases: the quick porous heart (configs/porous_heart.yaml as shipped) and Land P2 at h = 1.4
(configs/benchmarks/land_p2.yaml as shipped) by default; also land_p1 and land_p3 (their configs as
shipped), land_p1_N40 (its config at N = 40) and land_p2_h3 (its config at h = 3). Results: OUT.json and OUT.md.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

CASES = {  # config, settings
    "porous_heart_quick": (os.path.join(common.ROOT, "configs", "porous_heart.yaml"), []),
    "land_p2_h1.4": (common.config_path("land_p2"), []),
    "land_p2_h3": (common.config_path("land_p2"), ["mesh.parameters.h=3.0"]),
    "land_p1": (common.config_path("land_p1"), []),
    "land_p1_N40": (common.config_path("land_p1"), ["mesh.parameters.N=40"]),
    "land_p3": (common.config_path("land_p3"), []),
}


def probe_values(s):
    """The final values of each probe, a list per probe."""
    return [v if isinstance(v, list) else [v] for v in s.get("probes", {}).values()]


def probe_difference(old, new):
    """The largest difference of a probe's values between the binaries, relative to the probe's
    largest value (a component that is zero to round-off does not count as a relative change)."""
    diff = 0.0
    for a, b in zip(old, new):
        scale = max(max(abs(x) for x in a + b), 1e-300)
        diff = max(diff, max(abs(x - y) for x, y in zip(a, b)) / scale)
    return diff


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results", "binaries"))
    ap.add_argument("--cases", default="porous_heart_quick,land_p2_h1.4")
    args = ap.parse_args()
    cases = {c: CASES[c] for c in args.cases.split(",")}
    common.make_heart_fibers(args.new)
    work = os.path.join(common.ROOT, "out", "bench_binaries")
    rows = []
    for case, (config, settings) in cases.items():
        for rep in range(args.repeats):
            for label, exe in (("old", args.old), ("new", args.new)):
                r = common.run_poroheart(exe, config, os.path.join(work, f"{case}_{label}"), settings +
                                         (["output.vtu=false"] if case.startswith("land") else []))
                if r["rc"] != 0 or not r["summary"]:
                    sys.exit(f"{case} ({label}) failed: {common.first_line(r['stderr'])}")
                s = r["summary"]
                t = s["timings"]
                rows.append({"case": case, "binary": label, "repeat": rep, **common.metrics(s),
                             "assembly_s": round(t["assembly"], 3), "solve_s": round(t["solve"], 3),
                             "output_s": round(t["output"], 3),
                             "residual_assembly_s": round(t.get("residual_assembly", float("nan")), 3),
                             "residual_assemblies": s.get("assemblies", {}).get("residual"),
                             "jacobian_assembly_s": round(t.get("jacobian_assembly", float("nan")), 3),
                             "jacobian_assemblies": s.get("assemblies", {}).get("jacobian"),
                             "probes": probe_values(s)})
                print(f"{case:20s} {label}  {s['wall_time_s']:8.2f} s  newton {s['newton_iterations']}", flush=True)
    summary = {}
    for case in cases:
        by = {b: [r for r in rows if r["case"] == case and r["binary"] == b] for b in ("old", "new")}
        old_p, new_p = by["old"][0]["probes"], by["new"][0]["probes"]
        diff = probe_difference(old_p, new_p)
        summary[case] = {b: {"wall_time_s_min": min(r["wall_time_s"] for r in by[b]),
                             "wall_time_s": [r["wall_time_s"] for r in by[b]],
                             "assembly_s_min": min(r["assembly_s"] for r in by[b]),
                             "ms_per_residual_min": min(1e3 * r["residual_assembly_s"] / r["residual_assemblies"]
                                                        for r in by[b]),
                             "ms_per_jacobian_min": min(1e3 * r["jacobian_assembly_s"] / max(r["jacobian_assemblies"], 1)
                                                        for r in by[b]),
                             "newton_iterations": by[b][0]["newton_iterations"]} for b in by}
        summary[case]["probes_max_relative_difference"] = diff
        summary[case]["new_over_old"] = summary[case]["new"]["wall_time_s_min"] / summary[case]["old"]["wall_time_s_min"]
    result = {"machine": common.machine_info(), "old": args.old, "new": args.new, "summary": summary, "runs": rows}
    with open(args.out + ".json", "w") as f:
        json.dump(result, f, indent=1)
    with open(args.out + ".md", "w") as f:
        f.write(f"# Old binary against new binary ({result['machine']['date']}, "
                f"{result['machine'].get('Model name', '?')}, load {result['machine']['load_average']})\n\n")
        f.write("| case | old: wall time (s) | new: wall time (s) | new / old (best of each) | "
                "assembly (s, best) old / new | ms per residual (best) old / new | ms per Jacobian (best) old / new | "
                "Newton its old / new | probes: max rel. difference |\n|---|---|---|---|---|---|---|---|---|\n")
        for case, c in summary.items():
            f.write(f"| {case} | {', '.join(f'{x:.2f}' for x in c['old']['wall_time_s'])} | "
                    f"{', '.join(f'{x:.2f}' for x in c['new']['wall_time_s'])} | {c['new_over_old']:.3f} | "
                    f"{c['old']['assembly_s_min']:.2f} / {c['new']['assembly_s_min']:.2f} | "
                    f"{c['old']['ms_per_residual_min']:.2f} / {c['new']['ms_per_residual_min']:.2f} | "
                    f"{c['old']['ms_per_jacobian_min']:.1f} / {c['new']['ms_per_jacobian_min']:.1f} | "
                    f"{c['old']['newton_iterations']} / {c['new']['newton_iterations']} | "
                    f"{c['probes_max_relative_difference']:.1e} |\n")
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
