#!/usr/bin/env bash
# Runs `nhmd insert` on every corpus row (corpus/manifest and corpus/regressions/manifest) with
# the given binary and keeps each output and exit code in OUTDIR/<id>.vtk and OUTDIR/<id>.exit,
# so that two binaries can be compared byte for byte:
#   scripts/corpus-outputs.sh OLD_NHMD /tmp/old; scripts/corpus-outputs.sh NEW_NHMD /tmp/new
#   scripts/corpus-outputs.sh --compare /tmp/old /tmp/new
# Extra arguments after OUTDIR go to `nhmd insert` (e.g. --paper-only). gen/ files are made by
# the row's provenance command with the same binary; data/ files from the repository's data/.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
if [[ ${1:-} == --compare ]]; then
  old=$2 new=$3 differ=0
  for f in "$old"/*.exit; do
    id=$(basename "$f" .exit)
    if ! cmp -s "$f" "$new/$id.exit"; then echo "exit differs: $id ($(cat "$f") -> $(cat "$new/$id.exit" 2>/dev/null))"; differ=1; continue; fi
    if [[ -f $old/$id.vtk || -f $new/$id.vtk ]] && ! cmp -s "$old/$id.vtk" "$new/$id.vtk"; then
      echo "output differs: $id"; differ=1
    fi
  done
  [[ $differ == 0 ]] && echo "all $(ls "$old"/*.exit | wc -l) rows: same exit code and output bytes"
  exit $differ
fi
nhmd=$(realpath "$1"); out=$(realpath -m "$2"); shift 2
mkdir -p "$out"
scratch=$(mktemp -d); trap 'rm -rf "$scratch"' EXIT
for manifest in "$here/corpus/manifest" "$here/corpus/regressions/manifest"; do
  grep -v '^#' "$manifest" | grep -v '^[[:space:]]*$' | while IFS='|' read -r id cat target tool expect labels prov; do
    id=$(echo $id); target=$(echo $target); tool=$(echo $tool); prov=$(echo $prov)
    resolve() {
      case $1 in
        cases/*|regressions/*|gmsh/*) echo "$here/corpus/$1" ;;
        gen/*) echo "$scratch/$id/${1#gen/}" ;;
        data/*) echo "$here/$1" ;;
      esac
    }
    if [[ $target == gen/* || $tool == gen/* ]]; then
      mkdir -p "$scratch/$id"
      (cd "$scratch/$id" && "$nhmd" ${prov#nhmd } > /dev/null)
    fi
    rc=0
    "$nhmd" insert "$(resolve "$target")" "$(resolve "$tool")" -o "$out/$id.vtk" --quiet "$@" \
      > /dev/null 2> "$out/$id.stderr" || rc=$?
    echo $rc > "$out/$id.exit"
  done
done
# Extra cases beyond the corpus (surface and line targets, the ones that write an output):
# id | target generate arguments | tool generate arguments or data/ path.
extra=(
  "x-cross24-torus|quad-cross --lo 0 0 0 --hi 1 1 1 --cells 24 24 24|tri-torus --center 0.5 0.5 0.5 --radius 0.3 --inner-radius 0.1"
  "x-cross16-sphere|quad-cross --lo 0 0 0 --hi 1 1 1 --cells 16 16 16|tri-sphere --center 0.52 0.47 0.5 --radius 0.31 --subdivisions 3"
  "x-plane40-sphere-z0.44|quad-plane --lo -1.12 -1.12 -0.24 --hi 1.12 1.12 1.12 --cells 40 40 2 --axis 2|data/surfaces/sphere-standin.obj"
  "x-plane40-sphere-z0.55|quad-plane --lo -1.12 -1.12 -0.02 --hi 1.12 1.12 1.12 --cells 40 40 2 --axis 2|data/surfaces/sphere-standin.obj"
  "x-plane30-hexcyl|quad-plane --lo 0 0 0 --hi 1 1 1 --cells 30 30 2 --axis 2|hex-cylinder --center 0.5 0.5 0.1 --axis 2 --radius 0.2 --length 0.8"
  "x-plane20-torus-x|quad-plane --lo 0 0 0 --hi 1 1 1 --cells 2 20 20 --axis 0|tri-torus --center 0.5 0.5 0.5 --radius 0.3 --inner-radius 0.12"
  "x-lines-tetball|line-network --lo 0 0 0 --hi 1 1 1 --cells 12 12 12 --spacing 2|tet-ball --center 0.5 0.5 0.5 --radius 0.3"
  "x-hull-tube|quad-hull|hex-tube"
  "x-plane40-3holes|quad-plane --lo -1 -1 -1 --hi 1 1 1 --cells 40 40 2 --axis 2|data/surfaces/3holes-standin.off"
  "x-cross12-cube|quad-cross --lo -1 -1 -1 --hi 1 1 1 --cells 12 12 12|data/surfaces/cube.off"
  "x-plane30-cone|quad-plane --lo 0 0 0 --hi 1 1 1 --cells 30 30 2 --axis 2|tri-cone --center 0.5 0.5 0.2 --radius 0.25 --length 0.6"
)
for row in "${extra[@]}"; do
  IFS='|' read -r id tgen tool <<< "$row"
  mkdir -p "$scratch/$id"
  (cd "$scratch/$id" && "$nhmd" generate $tgen --seed 1 -o target.vtk > /dev/null)
  if [[ $tool == data/* ]]; then toolf=$here/$tool
  else (cd "$scratch/$id" && "$nhmd" generate $tool --seed 1 -o tool.vtk > /dev/null); toolf=$scratch/$id/tool.vtk; fi
  rc=0
  "$nhmd" insert "$scratch/$id/target.vtk" "$toolf" -o "$out/$id.vtk" --quiet "$@" > /dev/null 2> "$out/$id.stderr" || rc=$?
  echo $rc > "$out/$id.exit"
done
echo "$(ls "$out"/*.exit | wc -l) rows in $out"
