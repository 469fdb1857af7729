#!/usr/bin/env bash
# Remakes the stand-in surfaces of data/surfaces from their sources: each NAME.geo through
# Gmsh (surface mesh, MSH 2.2) and msh_to_surface.py (orientation made consistent and
# outward) into NAME-standin.off (.obj for decimated-max), and parametric.py for the sphere
# and the cylinder. Needs gmsh and python3. The committed files were made with Gmsh 4.8.4
# (Debian 12); another Gmsh or OpenCASCADE may place the nodes differently, which is why the
# files, not only their sources, are committed. cube.off is libigl's own and is not remade.
#   data/surfaces/regenerate.sh [--check]   (--check: report files that would change, exit 1)
set -euo pipefail
cd "$(dirname "$0")"
check=0
[ "${1:-}" = --check ] && check=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for geo in *.geo; do
  name=${geo%.geo}
  ext=off
  [ "$name" = decimated-max ] && ext=obj
  gmsh -2 "$geo" -format msh22 -o "$tmp/$name.msh" -v 2 > /dev/null
  python3 msh_to_surface.py "$tmp/$name.msh" "$tmp/$name-standin.$ext"
done
python3 parametric.py "$tmp"
mv "$tmp/sphere.obj" "$tmp/sphere-standin.obj"
mv "$tmp/cylinder.obj" "$tmp/cylinder-standin.obj"
status=0
for f in "$tmp"/*-standin.*; do
  base=$(basename "$f")
  if [ "$check" = 1 ]; then
    cmp -s "$f" "$base" || { echo "differs: data/surfaces/$base"; status=1; }
  else
    cp "$f" "$base"
  fi
done
exit $status
