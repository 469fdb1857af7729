#!/usr/bin/env python3
"""The tables of bench/README.md from nhmd_queries_bench JSON files (--benchmark_out=FILE
--benchmark_out_format=json); several files are merged (a later one replaces a benchmark
of an earlier one). q/ and pass/ rows are back-to-back pairs: nhmd and peer are the median
times, ratio the median of the per-pair ratios peer / nhmd (> 1: NHMD faster), with the
10th-90th percentile. read/ and build/ rows give the wall time per iteration. Standard
library only."""
import json
import re
import sys

PEER = {
    "edge_cells": "VTK GetCells(2, pts, list)",
    "edge_local": "VTK GetCells(2) + the cell's edge table",
    "face_cells": "VTK GetCells(face pts) minus the cell",
    "node_nodes": "VTK links + one-ring tables, sort/unique",
    "boundary_faces": "sort of all faces",
    "non_manifold_faces": "sort of all faces",
    "unique_faces": "sort of all faces",
    "unique_edges": "sort of all edges",
    "boundary_edges": "sort of the 2D cells' edges",
    "non_manifold_edges": "sort of the 2D cells' edges",
    "non_manifold_nodes": "sort of all (D-1)-entities + union-find",
}
VS_READ = "io::read_mesh, binary .vtk"
SCALE = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def fmt_ns(ns):
    for unit, s in (("s", 1e9), ("ms", 1e6), ("us", 1e3)):
        if ns >= s:
            return f"{ns / s:.3g} {unit}"
    return f"{ns:.0f} ns"


def main(paths):
    rows = {}
    loads = []
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        loads.append(data.get("context", {}).get("loadavg_at_start", "?"))
        for b in data["benchmarks"]:
            name = re.sub(r"/(iterations:\d+|manual_time|real_time)", "", b["name"])
            rows[name] = b
    print(f"load at start of each run (1, 5, 15 min): {'; '.join(loads)}")
    print()
    print("| query | mesh | numbering | NHMD | peer | peer time | ratio peer/NHMD (p10-p90) |")
    print("|---|---|---|---|---|---|---|")
    for name, b in sorted(rows.items()):
        parts = name.split("/")
        if parts[0] not in ("q", "pass", "vs_read"):
            continue
        _, what, mesh, order = parts
        if b.get("error_occurred"):
            print(f"| {what} | {mesh} | {order} | error: {b.get('error_message')} | | | |")
            continue
        if "ratio" not in b:
            unit = SCALE[b["time_unit"]]
            print(f"| {what} | {mesh} | {order} | {fmt_ns(b['real_time'] * unit)} | (none) | | |")
            continue
        per = "/query" if parts[0] == "q" else ""
        peer = VS_READ if parts[0] == "vs_read" else PEER.get(what, "?")
        print(f"| {what} | {mesh} | {order} | {fmt_ns(b['nhmd_ns'])}{per} | {peer} |"
              f" {fmt_ns(b['peer_ns'])}{per} | {b['ratio']:.2f} ({b['ratio_p10']:.2f}-{b['ratio_p90']:.2f}) |")
    print()
    for name, b in sorted(rows.items()):
        if name.startswith(("read/", "build/")):
            print(f"{name}: {fmt_ns(b['real_time'] * SCALE[b['time_unit']])}")


if __name__ == "__main__":
    main(sys.argv[1:])
