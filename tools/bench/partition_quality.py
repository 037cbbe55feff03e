#!/usr/bin/env python3
"""Partition quality on the porous heart (issue 17): PETSc's PTScotch partitioner, as poroheart
uses it, against the recursive coordinate bisection poroheart used before (cell centroids, each cut
halving the cells along the longest extent; reimplemented here, it is no longer in the code).

For each rank count the scene runs one step under `mpirun -np N` with field output; the pieces of
the first .pvtu give the cells of each rank (matched to the np = 1 mesh by their corner
coordinates). The same counting then applies to both partitions: a node is owned by the lowest
rank among its cells; per rank: cells, interface nodes (nodes of its cells that cells of other
ranks also hold) and ghost nodes (nodes of its cells that another rank owns: what it receives at
each ghost update). Dofs = nodes x (3 displacement + 1 pore pressure) on this Tet4 mesh. The
ghost dofs of poroheart's own summary.json are compared with the count here as a check.

    tools/bench/partition_quality.py [--exe build/poroheart] [--h 1.6] [--ranks 2,4,8]
                                     [--out tools/bench/results/partition_quality]
Results: OUT.csv and OUT.md.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy
import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

DOFS_PER_NODE = 4
ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
       "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMP_NUM_THREADS": "1"}


def run(exe, np_, h, outdir):
    cmd = ["mpirun", "-np", str(np_), exe, "run", os.path.join(common.ROOT, "configs", "porous_heart.yaml"), "-o", outdir,
           "--quiet", "--overwrite", "--set", f"mesh.parameters.h={h}", "--set", "time.t_end=0.001",
           "--set", "output.every=1", "--set", "output.fields=[displacement]"]
    subprocess.run(cmd, check=True, env=dict(os.environ, **ENV))
    with open(os.path.join(outdir, "summary.json")) as f:
        return json.load(f)


def read_pieces(outdir):
    """[(points, cells)] of the pieces of the first .pvtu (one .vtu on one rank), in rank order."""
    pvtu = glob.glob(os.path.join(outdir, "*_000000.pvtu"))
    files = [p.get("Source") for p in ET.parse(pvtu[0]).getroot().iter("Piece")] if pvtu else \
        [os.path.basename(glob.glob(os.path.join(outdir, "*_000000.vtu"))[0])]
    pieces = []
    for name in files:
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(outdir, name))
        reader.Update()
        grid = reader.GetOutput()
        points = vtk_to_numpy(grid.GetPoints().GetData())
        conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(grid.GetNumberOfCells(), -1)
        pieces.append((points, conn))
    return pieces


def bisection(centroids, parts):
    """The removed src/mesh/partition.cpp: recursive coordinate bisection of the cell centroids."""
    owner = np.zeros(len(centroids), dtype=int)

    def cut(ids, first, parts):
        if parts == 1:
            owner[ids] = first
            return
        c = centroids[ids]
        axis = int(np.argmax(c.max(axis=0) - c.min(axis=0)))
        left = parts // 2
        order = ids[np.lexsort((ids, c[:, axis]))]
        mid = len(ids) * left // parts
        cut(order[:mid], first, left)
        cut(order[mid:], first + left, parts - left)

    cut(np.arange(len(centroids)), 0, parts)
    return owner


def counts(cells, owner, parts, n_nodes):
    """Per rank: cells, interface nodes, ghost nodes."""
    node_owner = np.full(n_nodes, parts)
    ranks_of = [set() for _ in range(n_nodes)]
    for c, r in zip(cells, owner):
        for n in c:
            node_owner[n] = min(node_owner[n], r)
            ranks_of[n].add(r)
    rows = []
    for r in range(parts):
        mine = np.unique(cells[owner == r])
        interface = sum(1 for n in mine if len(ranks_of[n]) > 1)
        ghosts = int(np.sum(node_owner[mine] != r))
        rows.append((int(np.sum(owner == r)), interface, ghosts))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--h", type=float, default=1.6)
    ap.add_argument("--ranks", default="2,4,8")
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results", "partition_quality"))
    args = ap.parse_args()
    common.make_heart_fibers(args.exe)
    work = os.path.join(common.ROOT, "out", "bench_partition")
    run(args.exe, 1, args.h, os.path.join(work, "np1"))
    points, cells = read_pieces(os.path.join(work, "np1"))[0]
    index = {tuple(x): i for i, x in enumerate(points)}
    key = {tuple(sorted(tuple(points[n]) for n in c)): i for i, c in enumerate(cells)}
    centroids = points[cells].mean(axis=1)
    rows = []
    for parts in [int(r) for r in args.ranks.split(",")]:
        summary = run(args.exe, parts, args.h, os.path.join(work, f"np{parts}"))
        ptscotch = np.full(len(cells), -1)
        for r, (p, c) in enumerate(read_pieces(os.path.join(work, f"np{parts}"))):
            for cell in c:
                ptscotch[key[tuple(sorted(tuple(p[n]) for n in cell))]] = r
        assert (ptscotch >= 0).all() and len(index) == len(points)
        for method, owner in (("ptscotch", ptscotch), ("bisection", bisection(centroids, parts))):
            per_rank = counts(cells, owner, parts, len(points))
            for r, (n_cells, interface, ghosts) in enumerate(per_rank):
                row = {"h_mm": args.h, "ranks": parts, "method": method, "rank": r, "cells": n_cells,
                       "interface_dofs": interface * DOFS_PER_NODE, "ghost_dofs": ghosts * DOFS_PER_NODE}
                if method == "ptscotch":
                    row["ghost_dofs_poroheart"] = int(summary["partition"]["ghost_dofs"][r])
                rows.append(row)
    common.write_csv(args.out + ".csv", rows)
    lines = [f"# Partition quality, porous heart h = {args.h} mm ({len(cells)} Tet4, {len(points)} nodes)", "",
             ", ".join(f"{k}: {v}" for k, v in common.machine_info().items()), "",
             "| ranks | method | cells per rank (min-max) | interface dofs per rank (max / mean) | "
             "ghost dofs per rank (max / mean) |", "|---|---|---|---|---|"]
    for parts in sorted({r["ranks"] for r in rows}):
        for method in ("ptscotch", "bisection"):
            sel = [r for r in rows if r["ranks"] == parts and r["method"] == method]
            c = [r["cells"] for r in sel]
            i = [r["interface_dofs"] for r in sel]
            g = [r["ghost_dofs"] for r in sel]
            lines.append(f"| {parts} | {method} | {min(c)}-{max(c)} | {max(i)} / {np.mean(i):.0f} | "
                         f"{max(g)} / {np.mean(g):.0f} |")
    with open(args.out + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
