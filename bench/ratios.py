#!/usr/bin/env python3
"""vtk_time / nhmd_time for every NHMD benchmark that has a VTK twin in a Google Benchmark JSON
file (--benchmark_out=FILE --benchmark_out_format=json), from the repetitions of the same
process: the ratio of the medians and the ratio of the fastest repetitions (min), and each
side's spread over its repetitions ((max - min) / median). With
--benchmark_enable_random_interleaving=true the repetitions of the two sides alternate in a
random order, so both sample the same stretch of machine time. node_cells_paired rows are the
back-to-back pairs (links_bench.cpp): the median and 10th/90th percentile of the per-pair
ratios, over all pairs of all repetitions. Standard library only."""
import json
import re
import statistics
import sys
from collections import defaultdict

SCALE = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def stem(name):
    """build/n:100/ordered/fresh/nhmd/repeats:3/real_time -> build/n:100/ordered/fresh/nhmd"""
    return re.sub(r"/(repeats:\d+|real_time|manual_time|iterations:\d+|min_time:[\d.]+)", "", name)


def fmt(ns):
    for unit, s in (("s", 1e9), ("ms", 1e6), ("us", 1e3)):
        if ns >= s:
            return f"{ns / s:.3f} {unit}"
    return f"{ns:.1f} ns"


def spread(ts):
    return (max(ts) - min(ts)) / statistics.median(ts) if len(ts) > 1 else 0.0


def main(path):
    with open(path) as f:
        data = json.load(f)
    runs = defaultdict(list)  # stem -> [(real ns, cpu ns, benchmark entry)] per repetition
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            print(f"ERROR {b['name']}: {b.get('error_message')}")
            continue
        if b.get("run_type") == "aggregate":
            continue
        s = SCALE[b["time_unit"]]
        runs[stem(b.get("run_name", b["name"]))].append((b["real_time"] * s, b["cpu_time"] * s, b))
    ctx = data.get("context", {})
    print(f"{path}: {ctx.get('date', '?')}, load avg {ctx.get('load_avg', '?')}")
    print("ratio = vtk_time / nhmd_time (> 1: NHMD faster), real (wall) time; med = ratio of the")
    print("medians, min = ratio of the fastest repetitions, cpu = ratio of the median CPU times;")
    print("spread = (max - min) / median of one side's repetitions")
    print(f"{'benchmark':40} {'reps':>4} {'nhmd med':>10} {'twin':>10} {'twin med':>10} {'med':>6} {'min':>6} {'cpu':>6}"
          f" {'spread n/t':>11}")
    for name in sorted(runs):
        if not name.endswith("/nhmd"):
            continue
        base = name[: -len("/nhmd")]
        mine = runs[name]
        for twin in ("vtk", "vtk_serial"):
            theirs = runs.get(f"{base}/{twin}")
            if not theirs:
                continue
            tn = [r[0] for r in mine]
            tv = [r[0] for r in theirs]
            cn = statistics.median(r[1] for r in mine)
            cv = statistics.median(r[1] for r in theirs)
            mn, mv = statistics.median(tn), statistics.median(tv)
            print(f"{base:40} {len(tn):>4} {fmt(mn):>10} {twin:>10} {fmt(mv):>10} {mv / mn:>6.2f}"
                  f" {min(tv) / min(tn):>6.2f} {cv / cn:>6.2f} {spread(tn):>5.0%}/{spread(tv):<5.0%}")
    paired = sorted(n for n in runs if n.startswith("node_cells_paired/"))
    if paired:
        print()
        print("back-to-back pairs (ratio per pair = vtk / nhmd): median of the repetitions' medians,")
        print("range of the repetitions' medians, and the 10th-90th percentile within repetitions")
        print(f"{'benchmark':40} {'reps':>4} {'pairs':>6} {'nhmd ns':>8} {'vtk ns':>8} {'ratio':>6} {'rep range':>12}"
              f" {'p10-p90':>12} {'huge% n/v':>10}")
        for name in paired:
            cs = [r[2] for r in runs[name]]
            rs = [c["ratio"] for c in cs]
            huge = f"{cs[0].get('cj_huge_pct', 0):.0f}/{cs[0].get('vtk_cj_huge_pct', 0):.0f}"
            print(f"{name:40} {len(cs):>4} {int(sum(c['pairs'] for c in cs)):>6}"
                  f" {statistics.median(c['nhmd_ns'] for c in cs):>8.1f} {statistics.median(c['vtk_ns'] for c in cs):>8.1f}"
                  f" {statistics.median(rs):>6.3f} {min(rs):>5.3f}-{max(rs):<6.3f}"
                  f" {min(c['ratio_p10'] for c in cs):>5.3f}-{max(c['ratio_p90'] for c in cs):<6.3f} {huge:>10}")
    sizes = [(n, runs[n][0][2]) for n in sorted(runs) if n.startswith("build/") and "/fresh/" in n]
    if any("B_per_hex" in c for _, c in sizes):
        print()
        print("bytes per hex (topology: NHMD 2nnz+N+7 integers; VTK links + 32-bit cell array)")
        for name, c in sizes:
            if "B_per_hex" in c:
                extra = f"  links only {c['links_B_per_hex']:.2f}" if "links_B_per_hex" in c else ""
                print(f"  {name:50} {c['B_per_hex']:7.2f} B/hex   heap held {c['heap_B_per_hex']:7.2f} B/hex{extra}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: ratios.py RESULT.json [RESULT.json ...]")
    for i, p in enumerate(sys.argv[1:]):
        if i:
            print()
        main(p)
