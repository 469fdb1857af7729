#!/usr/bin/env bash
# Mutation testing by a list of planted changes (issue 19). No packaged C++ mutation tool
# exists on Debian 12, so the changes are written by hand in tests/mutations/mutants.txt (the
# format is at its top). For each mutant, one at a time:
#   1. the file is copied aside and the change applied in place (its `from` text must occur
#      exactly once, else the mutant is reported "bad" and skipped);
#   2. only what the mutant's tests need is rebuilt: the executables their CTest commands run
#      (and `nhmd`), with ninja, under a time limit;
#   3. its tests (a ctest regex) run under `nice` with a time limit, stopping at the first
#      failure: a failure or a timeout kills the mutant, all passing means it survived, a
#      build error makes it "stillborn" (left out of the ratio);
#   4. the file is restored (with a new modification time, so that ninja rebuilds it).
# The working tree is restored on every exit: normal end, error, Ctrl-C, SIGTERM, timeout (a
# trap), and after a SIGKILL at the next start (the copy aside and its path are kept in
# BUILD/mutate-state until restored). At the end the touched targets are rebuilt from the
# restored sources, so the build directory holds no mutant.
#
# Usage: scripts/mutate.sh [options]        (from the repository root, after a build with tests)
#   --build DIR          build directory, configured with -DNHMD_BUILD_TESTS=ON (default: build)
#   --list FILE          mutant list (default: tests/mutations/mutants.txt)
#   --only ID[,ID...]    run these mutants only        --skip ID[,ID...]   leave these out
#   --slow               also run the mutants marked `slow: yes` (headers most of the build includes)
#   --timeout S          time limit of each mutant's tests (default 300)
#   --build-timeout S    time limit of each mutant's build (default 900)
#   -j N                 ctest and ninja jobs (default 2)
#   --baseline           first run each mutant's tests on the unchanged code (a mutant whose
#                        tests already fail there is reported "baseline-fails")
#   --check              only check the list (every `from` found exactly once) and print it
#   --results FILE       also write the results as TSV (id, status, seconds, first failing test)
# Exit: 0 done (whatever survived), 2 bad usage or list, 3 the build directory is not usable.
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root" || exit 3
build=build list=tests/mutations/mutants.txt only="" skip="" slow=0 timeout_s=300 build_timeout=900
jobs=2 baseline=0 check_only=0 results=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --list) list=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --skip) skip=$2; shift 2 ;;
    --slow) slow=1; shift ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --build-timeout) build_timeout=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    --baseline) baseline=1; shift ;;
    --check) check_only=1; shift ;;
    --results) results=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "mutate.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ -f "$list" ] || { echo "mutate.sh: no mutant list $list" >&2; exit 2; }

# ---- the list: parsed by python3 into one record per mutant (fields separated by \x1f) ----
parse_list() {
  python3 - "$list" "$root" <<'PY'
import re, sys, os
path, root = sys.argv[1], sys.argv[2]
defs, blocks, cur = {}, [], {}
def unescape(s):
    return re.sub(r'\\(n|\\)', lambda m: '\n' if m.group(1) == 'n' else '\\', s)
for no, line in enumerate(open(path, encoding='utf-8'), 1):
    line = line.rstrip('\n')
    if line.startswith('#'):
        continue
    if not line.strip():
        if cur: blocks.append(cur); cur = {}
        continue
    if line.startswith('define '):
        _, name, rx = line.split(' ', 2)
        defs[name] = rx
        continue
    m = re.match(r'([a-z]+): ?(.*)$', line)
    if not m:
        sys.exit(f"{path}:{no}: not 'key: value': {line}")
    if m.group(1) in cur:
        sys.exit(f"{path}:{no}: '{m.group(1)}' twice in one block")
    cur[m.group(1)] = m.group(2)
    cur.setdefault('_line', no)
if cur: blocks.append(cur)
seen = set()
for b in blocks:
    where = f"{path}:{b['_line']}"
    for k in ('id', 'file', 'from', 'to', 'tests', 'why'):
        if k not in b: sys.exit(f"{where}: mutant without '{k}'")
    if b['id'] in seen: sys.exit(f"{where}: id {b['id']} twice")
    seen.add(b['id'])
    tests = re.sub(r'@([A-Z]+)', lambda m: defs[m.group(1)] if m.group(1) in defs else sys.exit(f"{where}: no define {m.group(1)}"), b['tests'])
    f = os.path.join(root, b['file'])
    if not os.path.isfile(f): sys.exit(f"{where}: no file {b['file']}")
    n = open(f, encoding='utf-8').read().count(unescape(b['from']))
    state = 'ok' if n == 1 else f"bad: 'from' occurs {n} times in {b['file']}"
    print('\x1f'.join([b['id'], b['file'], tests, b.get('slow', 'no'), state, b['why']]))
PY
}
records=$(parse_list) || exit 2

# Replace (apply) or check, exactly once: python3 apply FILE ID (reads the block again).
apply_mutant() {  # $1 id
  python3 - "$list" "$root" "$1" <<'PY'
import re, sys, os
path, root, want = sys.argv[1:4]
def unescape(s):
    return re.sub(r'\\(n|\\)', lambda m: '\n' if m.group(1) == 'n' else '\\', s)
cur, blocks = {}, []
for line in open(path, encoding='utf-8'):
    line = line.rstrip('\n')
    if line.startswith('#') or line.startswith('define '): continue
    if not line.strip():
        if cur: blocks.append(cur); cur = {}
        continue
    k, _, v = line.partition(':')
    cur[k] = v[1:] if v.startswith(' ') else v
if cur: blocks.append(cur)
b = next(b for b in blocks if b.get('id') == want)
f = os.path.join(root, b['file'])
text = open(f, encoding='utf-8').read()
old, new = unescape(b['from']), unescape(b['to'])
if text.count(old) != 1: sys.exit(f"mutate.sh: {want}: 'from' not found exactly once in {b['file']}")
open(f, 'w', encoding='utf-8').write(text.replace(old, new, 1))
PY
}

if [ "$check_only" = 1 ]; then
  bad=0
  while IFS=$'\x1f' read -r id file tests slowf state why; do
    printf '%-30s %-34s %-4s %s\n' "$id" "$file" "$slowf" "$state"
    [ "$state" = ok ] || bad=1
  done <<<"$records"
  echo "$(wc -l <<<"$records") mutants in $list"
  exit $bad
fi

[ -f "$build/build.ninja" ] && [ -f "$build/CTestTestfile.cmake" ] ||
  { echo "mutate.sh: $build is not a configured ninja build with tests (see README: scripts/build.sh)" >&2; exit 3; }
build=$(cd "$build" && pwd)

# ---- restoring: the copy aside and its path live in $state until the file is back ----
state="$build/mutate-state"
mkdir -p "$state"
restore() {
  if [ -f "$state/active" ]; then
    local f
    f=$(cat "$state/active")
    cat "$state/original" >"$f"  # a plain write: a new mtime, so ninja rebuilds the file
    touch "$f"
    rm -f "$state/active" "$state/original"
    echo "mutate.sh: restored $f" >&2
  fi
}
restore  # left over from a run that was killed
touched_targets=()
finish() {
  local rc=$?
  trap - EXIT INT TERM HUP
  restore
  if [ ${#touched_targets[@]} -gt 0 ]; then
    echo "mutate.sh: rebuilding the touched targets from the restored sources" >&2
    nice ninja -C "$build" -j "$jobs" $(printf '%s\n' "${touched_targets[@]}" | sort -u) >"$state/final-build.log" 2>&1 ||
      echo "mutate.sh: the final rebuild failed (see $state/final-build.log)" >&2
  fi
  exit $rc
}
trap finish EXIT
trap 'echo "mutate.sh: interrupted" >&2; exit 130' INT TERM HUP

# The executables (build-relative paths, as ninja names them) that the tests matching a regex
# run, and nhmd (the CLI the corpus and CLI tests call).
targets_for() {  # $1 regex
  ctest --test-dir "$build" -N -R "$1" --show-only=json-v1 2>/dev/null | python3 -c '
import json, os, sys
build = sys.argv[1]
d = json.load(sys.stdin)
out = set()
for t in d.get("tests", []):
    for a in t.get("command", []):
        if a.startswith(build + "/") and os.path.isfile(a) and os.access(a, os.X_OK):
            out.add(os.path.relpath(a, build))
nhmd = [p for p in ("src/cli/nhmd", "nhmd", "bin/nhmd") if os.path.isfile(os.path.join(build, p))]
out.update(nhmd[:1])
print(" ".join(sorted(out)))
print(len(d.get("tests", [])), file=sys.stderr)
' "$build"
}

in_csv() {  # $1 item, $2 comma list
  [ -n "$2" ] && [[ ",$2," == *",$1,"* ]]
}

run_tests() {  # $1 regex, $2 log; returns 0 pass, 1 fail, 124 timeout
  timeout -k 10 "$timeout_s" nice ctest --test-dir "$build" -R "$1" -j "$jobs" --stop-on-failure \
    --timeout "$timeout_s" --output-on-failure >"$2" 2>&1 </dev/null
  local rc=$?
  [ $rc -eq 0 ] && return 0
  [ $rc -eq 124 ] || [ $rc -eq 137 ] && return 124
  return 1
}

first_failed() {  # $1 log
  { grep -E '^\s*[0-9]+ - .* \((Failed|Timeout|SEGFAULT|Subprocess aborted|Exception|Child aborted)' "$1" ||
    grep -E 'Test +#[0-9]+: .*\*\*\*(Failed|Timeout|Exception)' "$1"; } | head -1 | sed -E 's/^\s*[0-9]+ - //; s/.*Test +#[0-9]+: //; s/ +\.+.*//; s/\s+\(.*//'
}

start_all=$(date +%s)
declare -a rows
killed=0 survived=0 stillborn=0 other=0
total=$(grep -c . <<<"$records")
n=0
echo "mutate.sh: $total mutants in $list; build $build; tests limited to ${timeout_s}s each mutant, builds to ${build_timeout}s"
while IFS=$'\x1f' read -r -u 3 id file tests slowf lstate why; do
  n=$((n + 1))
  if [ -n "$only" ] && ! in_csv "$id" "$only"; then continue; fi
  if in_csv "$id" "$skip"; then continue; fi
  if [ "$slowf" = yes ] && [ "$slow" = 0 ]; then
    rows+=("$id"$'\t'"skipped-slow"$'\t'"0"$'\t'"(slow: yes; run with --slow)"); other=$((other + 1)); continue
  fi
  if [ "$lstate" != ok ]; then
    rows+=("$id"$'\t'"bad"$'\t'"0"$'\t'"$lstate"); other=$((other + 1)); continue
  fi
  t0=$(date +%s)
  log="$state/$id"
  tg=$(targets_for "$tests" 2>"$log.count")
  ntests=$(cat "$log.count")
  if [ "${ntests:-0}" = 0 ]; then
    rows+=("$id"$'\t'"bad"$'\t'"0"$'\t'"no test matches $tests"); other=$((other + 1)); continue
  fi
  printf '[%d/%d] %-30s %s (%s tests) ... ' "$n" "$total" "$id" "$file" "$ntests"
  if [ "$baseline" = 1 ]; then
    timeout "$build_timeout" nice ninja -C "$build" -j "$jobs" $tg >"$log.build" 2>&1 </dev/null
    if ! run_tests "$tests" "$log.baseline"; then
      echo "baseline-fails ($(first_failed "$log.baseline"))"
      rows+=("$id"$'\t'"baseline-fails"$'\t'"$(( $(date +%s) - t0 ))"$'\t'"$(first_failed "$log.baseline")"); other=$((other + 1)); continue
    fi
  fi
  cp "$root/$file" "$state/original"
  echo "$root/$file" >"$state/active"
  if ! apply_mutant "$id"; then
    restore; rows+=("$id"$'\t'"bad"$'\t'"0"$'\t'"could not apply"); other=$((other + 1)); echo bad; continue
  fi
  for x in $tg; do touched_targets+=("$x"); done
  status="" detail=""
  if ! timeout -k 10 "$build_timeout" nice ninja -C "$build" -j "$jobs" $tg >"$log.build" 2>&1 </dev/null; then
    status=stillborn detail="build failed or took over ${build_timeout}s (see $log.build)"
    stillborn=$((stillborn + 1))
  else
    run_tests "$tests" "$log"
    case $? in
      0) status=survived; survived=$((survived + 1)) ;;
      124) status=killed; detail="timeout after ${timeout_s}s"; killed=$((killed + 1)) ;;
      *) status=killed; detail=$(first_failed "$log"); killed=$((killed + 1)) ;;
    esac
  fi
  restore 2>/dev/null
  secs=$(( $(date +%s) - t0 ))
  echo "$status (${secs}s) $detail"
  rows+=("$id"$'\t'"$status"$'\t'"$secs"$'\t'"$detail")
done 3<<<"$records"

wall=$(( $(date +%s) - start_all ))
echo
printf '%-30s %-14s %6s  %s\n' mutant status seconds "first failing test / note"
for r in "${rows[@]}"; do
  IFS=$'\t' read -r a b c d <<<"$r"
  printf '%-30s %-14s %6s  %s\n' "$a" "$b" "$c" "$d"
done
judged=$((killed + survived))
if [ $judged -gt 0 ]; then
  ratio=$(python3 -c "print(f'{$killed/$judged:.1%}')")
else
  ratio=n/a
fi
echo
echo "killed $killed, survived $survived, stillborn $stillborn, not run $other; kill ratio $killed/$judged = $ratio; wall time ${wall}s"
if [ -n "$results" ]; then
  { printf 'id\tstatus\tseconds\tdetail\n'; printf '%s\n' "${rows[@]}"; } >"$results"
fi
