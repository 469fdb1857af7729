#!/bin/sh
# corpus/gmsh/regenerate.sh [--check]
# Remakes the Gmsh-made corpus meshes from their sources: each NAME.geo here through Gmsh into
# NAME.msh (MSH 4.1 ASCII, the elements of the physical groups as Gmsh saves them). Targets and
# volume tools are meshed in 3D (-3), the closed triangle shells (tri-*.geo) in 2D (-2). Without
# --check it rewrites the .msh files here; with --check it compares and exits 1 listing the files
# that would change. The committed files were made with Gmsh 4.8.4 (Debian 12); another Gmsh or
# OpenCASCADE may place the nodes differently, which is why the meshes, not only their sources,
# are committed and are what the corpus rows read; --check with another Gmsh skips (exit 77).
# Needs gmsh on PATH (or GMSH=...).
set -eu
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
if [ $# -ne 0 ]; then echo "usage: $0 [--check]" >&2; exit 3; fi
gmsh=${GMSH:-gmsh}
made_with=4.8.4
version=$("$gmsh" --version 2>&1 | tail -n 1)
if [ "$check" = 1 ] && [ "$version" != "$made_with" ]; then
  echo "SKIP: gmsh $version; the committed meshes were made with Gmsh $made_with, another version may place nodes differently"
  exit 77
fi
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/nhmd-gmsh.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
status=0
n=0
for geo in "$here"/*.geo; do
  name=$(basename "$geo" .geo)
  case "$name" in tri-*) dim=-2 ;; *) dim=-3 ;; esac
  (cd "$here" && "$gmsh" "$dim" "$name.geo" -format msh41 -o "$scratch/$name.msh" -v 2 > "$scratch/$name.log" 2>&1) ||
    { echo "$name.geo: gmsh failed:" >&2; cat "$scratch/$name.log" >&2; exit 1; }
  if [ "$check" = 1 ]; then
    cmp -s "$scratch/$name.msh" "$here/$name.msh" || { echo "DIFFERS: corpus/gmsh/$name.msh"; status=1; }
  else
    cp "$scratch/$name.msh" "$here/$name.msh"
  fi
  n=$((n + 1))
done
if [ "$check" = 1 ]; then
  [ "$status" = 0 ] && echo "gmsh regenerate: $n meshes, every committed file byte-identical (Gmsh $version)"
else
  echo "gmsh regenerate: wrote $n meshes into $here (Gmsh $version)"
fi
exit $status
