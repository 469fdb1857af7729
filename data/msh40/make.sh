#!/usr/bin/env bash
# MSH 4.0 and MSH 1 test files (issue 18) for tests/io/msh40_test.cpp, from the mesh of
# ../second-order/hybrid.geo (hexahedra, prisms, tetrahedra and pyramids, four physical groups
# with names). Gmsh 4.8.4 and meshio 5.0 (Debian 12). Run in this folder; deterministic.
#   hybrid-41.msh        Gmsh's mesh, MSH 4.1 ASCII: what every 4.0 file must read as
#   hybrid-40.msh        the same mesh re-saved by Gmsh as MSH 4.0 ASCII (gmsh -save -format msh40)
#   hybrid-40-f.msh      Gmsh's MSH 4.0 ASCII of the mesh with a 3-component $NodeData view "f"
#                        = (x, 2y, x + 2y + 3z) (the view is added to hybrid-41.msh below, merged
#                        into Gmsh and saved by it with the mesh, PostProcessing.SaveMesh)
#   hybrid-40-icn.msh    Gmsh's MSH 4.0 ASCII with the $ElementData view "ICN 3D" of
#                        Plugin(AnalyseMeshQuality) (one value per 3D element)
#   hybrid-41-icn.msh    the same view saved as MSH 4.1 ASCII
#   hybrid-40b.msh       binary MSH 4.0, little-endian: hybrid-40-f.msh with the $ElementData of
#   hybrid-40b-be.msh    hybrid-40-icn.msh, transcribed by ascii40_to_binary.py (Gmsh 4.8 cannot
#                        write binary 4.0); -be: the same big-endian
#   hybrid-40b-meshio.msh  meshio 5.0's binary MSH 4.0 writer on hybrid-40.msh's points and cells
#                        (no $Entities, element tags from 0, one entity tag for all blocks): an
#                        independent writer. Written without cell data: meshio numbers the
#                        elements from 0 and their $ElementData entries from 1, which is no mesh
#   hybrid-msh1.msh      the mesh saved by Gmsh as MSH 1 ($NOD/$ELM), which nhmd refuses
set -euo pipefail
cd "$(dirname "$0")"
gmsh ../second-order/hybrid.geo -3 -v 2 -format msh41 -o hybrid-41.msh
gmsh hybrid-41.msh -v 2 -save -format msh40 -o hybrid-40.msh
gmsh hybrid-41.msh -v 2 -save -format msh1 -o hybrid-msh1.msh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 - hybrid-41.msh "$tmp/f41.msh" <<'PY'
import sys
text = open(sys.argv[1]).read()
lines = text.split("\n")
i = lines.index("$Nodes")
blocks, total = (int(v) for v in lines[i + 1].split()[:2])
j, coords = i + 2, {}
for _ in range(blocks):
    n = int(lines[j].split()[3])
    tags = [int(t) for t in lines[j + 1:j + 1 + n]]
    for k, t in enumerate(tags):
        coords[t] = [float(v) for v in lines[j + 1 + n + k].split()[:3]]
    j += 1 + 2 * n
assert len(coords) == total
out = ["$NodeData", "1", '"f"', "1", "0", "3", "0", "3", str(total)]
for t in sorted(coords):
    x, y, z = coords[t]
    out.append(f"{t} {x!r} {2 * y!r} {x + 2 * y + 3 * z!r}")
open(sys.argv[2], "w").write(text + "\n".join(out) + "\n$EndNodeData\n")
PY
cat > "$tmp/views.geo" <<GEO
Merge "$tmp/f41.msh";
Plugin(AnalyseMeshQuality).ICNMeasure = 1;
Plugin(AnalyseMeshQuality).JacobianDeterminant = 0;
Plugin(AnalyseMeshQuality).CreateView = 1;
Plugin(AnalyseMeshQuality).Run;
PostProcessing.SaveMesh = 1;
Mesh.MshFileVersion = 4.0;
Save View[0] "$PWD/hybrid-40-f.msh";
Save View[1] "$PWD/hybrid-40-icn.msh";
Mesh.MshFileVersion = 4.1;
Save View[1] "$PWD/hybrid-41-icn.msh";
GEO
gmsh "$tmp/views.geo" -0 -v 2
/usr/bin/python3 - hybrid-40-f.msh hybrid-40-icn.msh "$tmp/fe40.msh" <<'PY'
import sys
f = open(sys.argv[1]).read()
icn = open(sys.argv[2]).read()
a = icn.index("$ElementData")
b = icn.index("$EndElementData") + len("$EndElementData\n")
open(sys.argv[3], "w").write(f + icn[a:b])
PY
/usr/bin/python3 ascii40_to_binary.py "$tmp/fe40.msh" hybrid-40b.msh
/usr/bin/python3 ascii40_to_binary.py "$tmp/fe40.msh" hybrid-40b-be.msh --big-endian
# meshio 5.0 takes Gmsh's "4 0 8" header (printed with %g) for MSH 4.1: it reads these files
# only with the header "4.0". meshio also checks the transcription of the mesh sections
# (hybrid-40.msh transcribed alone: meshio's binary $ElementData reader wants the tags 1..N).
/usr/bin/python3 ascii40_to_binary.py hybrid-40.msh "$tmp/mesh40b.msh"
/usr/bin/python3 - hybrid-40.msh hybrid-40b-meshio.msh "$tmp/mesh40b.msh" "$tmp" <<'PY'
import sys
import meshio
import numpy as np
def read40(path, tmp):
    data = open(path, "rb").read().replace(b"$MeshFormat\n4 ", b"$MeshFormat\n4.0 ", 1)
    open(tmp + "/h.msh", "wb").write(data)
    return meshio.read(tmp + "/h.msh")
m = read40(sys.argv[1], sys.argv[4])
m0 = meshio.Mesh(m.points, m.cells)  # without cell data: meshio numbers the elements from 0
meshio.gmsh.write(sys.argv[2], m0, fmt_version="4.0", binary=True)  # but their $ElementData from 1
mb = read40(sys.argv[3], sys.argv[4])
assert np.array_equal(mb.points, m.points)
assert [c.type for c in mb.cells] == [c.type for c in m.cells]
assert all(np.array_equal(x.data, y.data) for x, y in zip(mb.cells, m.cells))
for k in ("gmsh:physical", "gmsh:geometrical"):
    assert all(np.array_equal(x, y) for x, y in zip(mb.cell_data[k], m.cell_data[k]))
PY
