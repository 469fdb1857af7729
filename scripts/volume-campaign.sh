#!/usr/bin/env bash
# scripts/volume-campaign.sh [-n N] [-s SEED] [-j JOBS] [-o DIR] [-b BUILD_DIR]
# The figures of issue 13: N random volume cases per target type (hex, tet, prism, hybrid;
# generators/volume_case.hpp draws them from seeds SEED..SEED+N-1), each inserted and judged by
# the reference oracles (tests/campaign/volume_campaign.cpp). JOBS shards run at once (nice),
# each into DIR/shard-K; the merged table and DIR/summary.json follow, and DIR/manifest holds
# a ready corpus/regressions row for every case that failed (files in DIR/shard-K/regressions).
# Exit 1 if any output failed an oracle or a case threw (a bug), else 0.
# Needs a build with the reference oracles and the tests (scripts/build.sh does both).
set -euo pipefail
n=1000 seed=1 jobs=2 dir=volume-campaign build=build
while getopts "n:s:j:o:b:" opt; do
  case $opt in
    n) n=$OPTARG ;; s) seed=$OPTARG ;; j) jobs=$OPTARG ;; o) dir=$OPTARG ;; b) build=$OPTARG ;;
    *) echo "usage: $0 [-n N] [-s SEED] [-j JOBS] [-o DIR] [-b BUILD_DIR]" >&2; exit 3 ;;
  esac
done
driver="$build/tests/nhmd_volume_campaign"
[ -x "$driver" ] || { echo "$0: $driver not built (cmake -DNHMD_BUILD_TESTS=ON with the reference, then ninja nhmd_volume_campaign)" >&2; exit 3; }
mkdir -p "$dir"
commit=$(git -C "$(dirname "$0")" rev-parse --short HEAD 2>/dev/null || echo unknown)
echo "volume campaign: $n cases per target type, seeds $seed..$((seed + n - 1)), $jobs shards, load: $(cut -d' ' -f1-3 /proc/loadavg)"
pids=()
for ((k = 0; k < jobs; k++)); do
  nice "$driver" --per-type "$n" --seed "$seed" --shard "$k/$jobs" --out "$dir/shard-$k" --note "commit $commit" > "$dir/shard-$k.log" 2> "$dir/shard-$k.err" &
  pids+=($!)
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=1; done
python3 - "$dir" "$jobs" <<'EOF'
import json, sys, os
d, jobs = sys.argv[1], int(sys.argv[2])
keys = ["cases", "passed", "remedied", "failed", "oracle", "error", "insert_seconds", "check_seconds"]
def add(a, b):
    for k in keys: a[k] = a.get(k, 0) + b.get(k, 0)
total, targets, tools, kinds = {}, {}, {}, {}
manifest = []
for k in range(jobs):
    s = json.load(open(os.path.join(d, f"shard-{k}", "summary.json")))
    add(total, s)
    for name, t in s.get("targets", {}).items(): add(targets.setdefault(name, {}), t)
    for name, t in s.get("tools", {}).items(): add(tools.setdefault(name, {}), t)
    for name, c in s.get("failure_kinds", {}).items(): kinds[name] = kinds.get(name, 0) + c
    for line in open(os.path.join(d, f"shard-{k}", "manifest")):
        if not line.startswith("#") or "nhmd_volume_campaign --seed" in line:
            manifest.append(line)
print(f"{'kind':<27} {'cases':>6} {'passed':>7} {'%':>7} {'remedied':>8} {'failed':>6} {'oracle':>6} {'error':>6} {'insert_s':>9} {'check_s':>9}")
def row(label, t):
    pct = 100.0 * t["passed"] / t["cases"] if t["cases"] else 0
    print(f"{label:<27} {t['cases']:>6} {t['passed']:>7} {pct:>6.2f}% {t['remedied']:>8} {t['failed']:>6} {t['oracle']:>6} {t['error']:>6} {t['insert_seconds']:>9.1f} {t['check_seconds']:>9.1f}")
for name in sorted(targets): row("target " + name, targets[name])
for name in sorted(tools): row("tool " + name, tools[name])
row("all", total)
if kinds: print("reported failures by kind (cases that report it):")
for name in sorted(kinds): print(f"  {kinds[name]:>6}  {name}")
json.dump({"total": total, "targets": targets, "tools": tools, "failure_kinds": kinds}, open(os.path.join(d, "summary.json"), "w"), indent=2)
open(os.path.join(d, "manifest"), "w").writelines(manifest)
EOF
echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg); rows for corpus/regressions: $dir/manifest ($(grep -vc '^#' "$dir/manifest" || true)), files in $dir/shard-*/regressions"
exit $status
