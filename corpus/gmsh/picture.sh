#!/bin/sh
# corpus/gmsh/picture.sh MESH.msh [MORE.msh ...] OUT.png
# A cross-section picture of Gmsh-made meshes, to look at a case before its row is committed:
# Gmsh draws the 3D cells behind the plane y = 2 (whole cells, coloured by type: hexahedra blue,
# prisms yellow, pyramids orange, tetrahedra white), seen from +y. Needs gmsh and xvfb-run
# (Debian: xvfb); not used by the tests.
set -eu
if [ $# -lt 2 ]; then echo "usage: $0 MESH.msh [MORE.msh ...] OUT.png" >&2; exit 3; fi
scratch=$(mktemp -d "${TMPDIR:-/tmp}/nhmd-picture.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
geo="$scratch/view.geo"
: > "$geo"
while [ $# -gt 1 ]; do echo "Merge \"$(realpath "$1")\";" >> "$geo"; shift; done
out=$(realpath -m "$1")
cat >> "$geo" <<GEO
General.GraphicsWidth = 1000;  General.GraphicsHeight = 800;
General.Trackball = 0;  General.RotationX = -75;  General.RotationY = 0;  General.RotationZ = 200;
General.ScaleX = 0.75;  General.ScaleY = 0.75;  General.ScaleZ = 0.75;  General.SmallAxes = 1;
Mesh.ColorCarousel = 0;
Mesh.Color.Hexahedra = {80, 140, 230};  Mesh.Color.Prisms = {235, 210, 40};
Mesh.Color.Pyramids = {230, 120, 40};   Mesh.Color.Tetrahedra = {240, 240, 240};
Mesh.SurfaceFaces = 0;  Mesh.SurfaceEdges = 0;  Mesh.Lines = 0;  Mesh.Points = 0;
Mesh.VolumeFaces = 1;  Mesh.VolumeEdges = 1;
General.ClipWholeElements = 1;
General.Clip0A = 0;  General.Clip0B = -1;  General.Clip0C = 0;  General.Clip0D = 2.0;
Mesh.Clip = 1;
Print "$out";
Exit;
GEO
xvfb-run -a -s "-screen 0 1200x1000x24" "${GMSH:-gmsh}" "$geo" > "$scratch/log" 2>&1 || { cat "$scratch/log" >&2; exit 1; }
echo "wrote $out"
