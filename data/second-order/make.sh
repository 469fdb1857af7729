#!/usr/bin/env bash
# Second-order meshes written by Gmsh 4.8.4 (Debian 12) and meshio 5.0, for
# tests/io/second_order_test.cpp (issue 18, --linear). Run in this folder; deterministic.
#   hybrid-o1.msh              order 1 (MSH 4.1 ASCII): what --linear must give back from 4.1
#   hybrid-o1-22.msh           order 1 (MSH 2.2 ASCII): the same from 2.2 (Gmsh orders 2.2's
#                              nodes and elements otherwise)
#   hybrid-o2.msh              order 2, complete (MSH 4.1 ASCII): tri6 quad9 tet10 hex27 wedge18 pyramid14
#   hybrid-o2-22.msh           the same in MSH 2.2 ASCII
#   hybrid-o2i-22b.msh         order 2, incomplete (Mesh.SecondOrderIncomplete, MSH 2.2 binary):
#                              tri6 quad8 tet10 hex20 wedge15 pyramid13 (meshio 5.0 cannot read wedge15)
#   hybrid-o2i-41b.msh         the same in MSH 4.1 binary
#   nopyr-o1.vtk               the mesh without the tetrahedral block (no pyramids: VTK has no
#                              14-node pyramid, and Gmsh 4.8 writes its 13-node pyramids as VTK type
#                              14 with 13 nodes), order 1, legacy VTK
#   nopyr-o1-22.msh            the same in MSH 2.2 ASCII (the order of nopyr-o2.vtu's source)
#   nopyr-o2.vtk               order 2, complete, Gmsh's legacy VTK: types 22 28 29 32
#   nopyr-o2i.vtk              order 2, incomplete, Gmsh's legacy VTK: types 22 23 25 26
#   nopyr-o2.vtu               nopyr-o2's MSH read and written by meshio as VTU (binary, zlib),
#                              with point data f = x + 2y + 3z and the cell data of the MSH tags
set -euo pipefail
cd "$(dirname "$0")"
g() { gmsh hybrid.geo -3 -v 2 "$@"; }
g -order 1 -format msh41 -o hybrid-o1.msh
g -order 1 -format msh22 -o hybrid-o1-22.msh
g -order 2 -format msh41 -o hybrid-o2.msh
g -order 2 -format msh22 -o hybrid-o2-22.msh
g -order 2 -setnumber Mesh.SecondOrderIncomplete 1 -format msh22 -bin -o hybrid-o2i-22b.msh
g -order 2 -setnumber Mesh.SecondOrderIncomplete 1 -format msh41 -bin -o hybrid-o2i-41b.msh
g -setnumber pyramids 0 -order 1 -format vtk -o nopyr-o1.vtk
g -setnumber pyramids 0 -order 1 -format msh22 -o nopyr-o1-22.msh
g -setnumber pyramids 0 -order 2 -format vtk -o nopyr-o2.vtk
g -setnumber pyramids 0 -order 2 -setnumber Mesh.SecondOrderIncomplete 1 -format vtk -o nopyr-o2i.vtk
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
g -setnumber pyramids 0 -order 2 -format msh22 -o "$tmp/nopyr-o2.msh"
/usr/bin/python3 - "$tmp/nopyr-o2.msh" nopyr-o2.vtu <<'PY'
import sys
import meshio
m = meshio.read(sys.argv[1])
p = m.points
m.point_data = {"f": p[:, 0] + 2 * p[:, 1] + 3 * p[:, 2]}
m.cell_data = {"physical": m.cell_data["gmsh:physical"]}
m.field_data = {}
meshio.write(sys.argv[2], m)
PY
