#!/bin/sh
# data/check/make.sh: remakes wedges-gmsh-order.vtk from wedges.geo with Gmsh 4.8.4 (Debian 12):
# Gmsh writes the wedges in VTK's order, then each wedge line of CELLS ("6 a b c d e f") is
# rewritten in Gmsh's prism order (a c b d f e), the mistake the file is a test of.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/nhmd-wedges.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
gmsh -3 wedges.geo -format vtk -o "$scratch/wedges.vtk" -v 2
awk '/^CELLS /{cells=1; print; next} /^CELL_TYPES /{cells=0}
     cells && $1 == 6 {print $1, $2, $4, $3, $5, $7, $6; next} {print}' "$scratch/wedges.vtk" > wedges-gmsh-order.vtk
