#!/bin/sh
# corpus/regenerate.sh [--check] NHMD_BINARY
# Re-runs the provenance command of every manifest row whose files are committed (cases/...,
# regressions/...) in a scratch folder. Without --check it copies the results into corpus/cases/
# and corpus/regressions/; with --check it fails (exit 1) if any byte differs from the committed
# file, listing the differing files.
set -eu
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
if [ $# -ne 1 ]; then echo "usage: $0 [--check] NHMD_BINARY" >&2; exit 3; fi
nhmd=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/nhmd-corpus.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
status=0
rows=0
# Fields: id | category | target | tool | expect | labels | provenance
# Both manifests: corpus/manifest (files in cases/) and corpus/regressions/manifest (files in
# regressions/).
grep -hv '^#' "$here/manifest" "$here/regressions/manifest" | grep -v '^[[:space:]]*$' | while IFS='|' read -r id cat target tool expect labels cmd; do
  id=$(echo "$id" | xargs); target=$(echo "$target" | xargs); tool=$(echo "$tool" | xargs)
  cmd=$(echo "$cmd" | sed 's/^ *//; s/ *$//')
  outs=""
  for f in $target $tool; do
    case "$f" in cases/*|regressions/*) outs="$outs $f" ;; esac
  done
  [ -n "$outs" ] || continue
  case "$cmd" in "nhmd generate "*) ;; *) echo "$id: provenance is not an nhmd generate command: $cmd" >&2; exit 1 ;; esac
  mkdir -p "$scratch/$id"
  # The command runs in its output folder, with 'nhmd' the binary under test.
  (cd "$scratch/$id" && eval "\"$nhmd\" ${cmd#nhmd }" > /dev/null) || { echo "$id: command failed: $cmd" >&2; exit 1; }
  for f in $outs; do
    made="$scratch/$id/$(basename "$f")"
    if [ "$check" = 1 ]; then
      if ! cmp -s "$made" "$here/$f"; then echo "DIFFERS: $f (case $id)"; echo x >> "$scratch/failed"; fi
    else
      cp "$made" "$here/$f"
    fi
  done
  echo x >> "$scratch/rows"
done
[ -f "$scratch/rows" ] && rows=$(wc -l < "$scratch/rows")
if [ -f "$scratch/failed" ]; then
  echo "regenerate: $(wc -l < "$scratch/failed") committed file(s) differ from what the manifest's commands make now" >&2
  exit 1
fi
if [ "$check" = 1 ]; then echo "regenerate: $rows cases, every committed file byte-identical"; else echo "regenerate: wrote the files of $rows cases into $here/cases and $here/regressions"; fi
exit $status
