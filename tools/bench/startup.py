#!/usr/bin/env python3
"""The cost of starting poroheart: the process's wall time (as seen from here) against the run's
own wall time in its summary.json, for an old and a new binary, alternating (old, new, old, ...),
one process at a time. The difference is what a run pays before and after its scene: loading the
shared libraries, MPI's and PETSc's initialisation, their finalisation.

    tools/bench/startup.py OLD_EXE NEW_EXE [--repeats 5] [--out tools/bench/results/startup]

Cases: `poroheart --version` (the shared libraries only), Land P1 at N = 10 and N = 20 and Land
P2 at h = 3 (their configs as shipped, without VTU output). Writes OUT.json (every run) and OUT.md
(the medians, and the number of shared libraries each binary loads, from ldd).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

CASES = {
    "land_p1 N=10": ("land_p1", ["mesh.parameters.N=10"]),
    "land_p1 N=20": ("land_p1", ["mesh.parameters.N=20"]),
    "land_p2 h=3": ("land_p2", ["mesh.parameters.h=3.0"]),
}


def shared_libraries(exe):
    out = subprocess.run(["ldd", exe], capture_output=True, text=True).stdout
    return sum(1 for line in out.splitlines() if "=>" in line or line.strip().startswith("/"))


def version_time(exe):
    t0 = time.time()
    subprocess.run([exe, "--version"], check=True, capture_output=True)
    return time.time() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results", "startup"))
    args = ap.parse_args()
    binaries = {"old": os.path.abspath(args.old), "new": os.path.abspath(args.new)}
    work = os.path.join(common.ROOT, "out", "bench_startup")
    rows = []
    for rep in range(args.repeats):
        for label, exe in binaries.items():
            rows.append({"case": "--version", "binary": label, "repeat": rep, "process_s": version_time(exe),
                         "run_s": 0.0})
            for case, (config, sets) in CASES.items():
                r = common.run_poroheart(exe, common.config_path(config), os.path.join(work, label),
                                         sets + ["output.vtu=false"])
                if r["rc"] != 0 or not r["summary"]:
                    sys.exit(f"{case} ({label}) failed: {common.first_line(r['stderr'])}")
                rows.append({"case": case, "binary": label, "repeat": rep, "process_s": r["elapsed_s"],
                             "run_s": r["summary"]["wall_time_s"], "dofs": r["summary"]["dofs"]["total"],
                             "result": r["summary"]["probes"]})
    info = common.machine_info()
    with open(args.out + ".json", "w") as f:
        json.dump({"machine": info, "old": binaries["old"], "new": binaries["new"], "runs": rows}, f, indent=1)
    lines = [f"# Start-up cost of poroheart, old against new binary ({info['date']}, {info.get('Model name', '?')}, "
             f"load at start {info['load_average']})", "",
             "Made by tools/bench/startup.py: the medians of " + str(args.repeats) + " alternating runs, one "
             "process at a time. process: the wall time of the whole process as seen by the script; run: the "
             "scene's own wall time (summary.json); start-up = process - run.", "",
             f"Shared libraries loaded (ldd): old {shared_libraries(binaries['old'])}, new "
             f"{shared_libraries(binaries['new'])}.", "",
             "| case | dofs | process old (s) | process new (s) | run old (s) | run new (s) | start-up old (s) | "
             "start-up new (s) | same results |", "|---|---|---|---|---|---|---|---|---|"]
    for case in ["--version"] + list(CASES):
        med = {}
        for label in binaries:
            sel = [r for r in rows if r["case"] == case and r["binary"] == label]
            med[label] = {k: statistics.median(r[k] for r in sel) for k in ("process_s", "run_s")}
            med[label]["result"] = sel[-1].get("result")
        same = "yes" if med["old"]["result"] == med["new"]["result"] else "no"
        dofs = next((r.get("dofs", "") for r in rows if r["case"] == case), "")
        lines.append(f"| {case} | {dofs} | {med['old']['process_s']:.3f} | {med['new']['process_s']:.3f} | "
                     f"{med['old']['run_s']:.3f} | {med['new']['run_s']:.3f} | "
                     f"{med['old']['process_s'] - med['old']['run_s']:.3f} | "
                     f"{med['new']['process_s'] - med['new']['run_s']:.3f} | {same if case != '--version' else ''} |")
    with open(args.out + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
