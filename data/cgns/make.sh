#!/usr/bin/env bash
# A CGNS file written by another tool than nhmd, for tests/io/cgns_test.cpp: TetGen 1.5 meshes
# the unit cube (cube.poly) and CGNS's own converter tetgen_to_cgns (Debian's cgns-convert, CGNS
# 3.4) writes it: sections "Edges" (BAR_2), "Tri Group 1".."6" (TRI_3, one per cube facet) and
# "Tetrahedra" (TETRA_4), in that element-id order. Run in this folder.
set -euo pipefail
cd "$(dirname "$0")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp cube.poly "$tmp/"
(cd "$tmp" && tetgen -pq1.4a0.02Q cube.poly && tetgen_to_cgns cube.1 tetgen-cube.cgns > /dev/null)
cp "$tmp/tetgen-cube.cgns" .
