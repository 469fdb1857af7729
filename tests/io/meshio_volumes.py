#!/usr/bin/python3
"""Independent read-back check for nhmd's writers: reads FILE with meshio and prints

    points N
    block TYPE COUNT MIN      one line per cell block, in meshio's block order
    cell_data NAME v v ...    integer cell data, concatenated over the blocks

MIN is, for 3D cells, the minimum signed volume over the block's cells, each cell decomposed
into tets (cell centroid + each outward face fanned from its first node) in meshio's own node
order. That is VTK's for every type except the wedge: meshio 5 keeps wedges in Gmsh's order
(its VTK/VTU readers and writers apply {0,2,1,3,5,4}; see meshio/_vtk_common.py), so the wedge
faces below are translated with meshio's own vtk_to_meshio_order when it has one. A cell whose
file order is mirrored comes out negative. For 2D cells MIN is the minimum area (the norm of the
fanned vector area, > 0 unless degenerate: a signed area of a projection would mean nothing for
a surface in 3D); for lines the minimum length; 0 for vertices. Run with /usr/bin/python3 (the
python that has meshio).

Usage: meshio_volumes.py FILE [MESHIO_FORMAT]
       meshio_volumes.py --many FILE...   (one python start for many files: each report is
                                           preceded by "file FILE" and followed by "status 0|1")
Exit code 0 on success; meshio's error and exit code 1 if it cannot read the file (--many: 0
unless the usage is wrong; read each file's status line).
"""
import sys

import meshio
import numpy as np

# Outward faces of a positive cell, in VTK node order.
FACES_VTK = {
    "tetra": [(0, 2, 1), (0, 1, 3), (1, 2, 3), (2, 0, 3)],
    "pyramid": [(0, 3, 2, 1), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
    "wedge": [(0, 1, 2), (3, 5, 4), (0, 2, 5, 3), (2, 1, 4, 5), (1, 0, 3, 4)],
    "hexahedron": [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
}
VTK_IDS = {"tetra": 10, "pyramid": 14, "wedge": 13, "hexahedron": 12}


def meshio_faces():
    """FACES_VTK re-indexed into meshio's node order (meshio cell[i] = VTK cell[order[i]])."""
    try:
        from meshio._vtk_common import vtk_to_meshio_order
    except ImportError:  # older meshio: VTK order throughout
        return FACES_VTK
    faces = {}
    for kind, fl in FACES_VTK.items():
        order = vtk_to_meshio_order(VTK_IDS[kind])
        if order is None:
            faces[kind] = fl
            continue
        inverse = {int(v): i for i, v in enumerate(order)}  # VTK index -> meshio index
        faces[kind] = [tuple(inverse[v] for v in f) for f in fl]
    return faces


FACES = meshio_faces()
SURFACE = {"triangle", "quad", "polygon"}


def volumes(points, cells, faces):
    p = points[cells]                      # (n, k, 3)
    ctr = p.mean(axis=1)                   # (n, 3)
    vol = np.zeros(len(cells))
    for face in faces:
        a = p[:, face[0]] - ctr
        for i in range(1, len(face) - 1):
            b = p[:, face[i]] - ctr
            c = p[:, face[i + 1]] - ctr
            vol += np.einsum("ij,ij->i", a, np.cross(b, c)) / 6.0
    return vol


def areas(points, cells):
    p = points[cells]
    area = np.zeros((len(cells), 3))
    for i in range(1, cells.shape[1] - 1):
        area += 0.5 * np.cross(p[:, i] - p[:, 0], p[:, i + 1] - p[:, 0])
    return np.linalg.norm(area, axis=1)


def report(path, file_format=None):
    try:
        mesh = meshio.read(path, file_format=file_format)
    except Exception as e:  # noqa: BLE001 - any failure to read is the answer
        print(f"meshio could not read {path}: {type(e).__name__}: {e}")
        return 1
    points = np.asarray(mesh.points, dtype=float)
    if points.ndim == 2 and points.shape[1] == 2:
        points = np.hstack([points, np.zeros((len(points), 1))])
    print(f"points {len(points)}")
    for block in mesh.cells:
        data = np.asarray(block.data, dtype=np.int64)
        n = len(data)
        if n == 0:
            measure = 0.0
        elif block.type in FACES:
            measure = float(volumes(points, data, FACES[block.type]).min())
        elif block.type in SURFACE:
            measure = float(areas(points, data).min())
        elif block.type == "line":
            measure = float(np.linalg.norm(points[data[:, 1]] - points[data[:, 0]], axis=1).min())
        else:
            measure = 0.0
        print(f"block {block.type} {n} {measure!r}")
    for name, arrays in mesh.cell_data.items():
        values = np.concatenate([np.asarray(a).ravel() for a in arrays]) if arrays else np.array([])
        if values.size and not np.all(np.isfinite(values)):
            continue
        if values.size and not np.all(np.asarray(values, dtype=float) == np.round(np.asarray(values, dtype=float))):
            continue  # not integer data: nhmd keeps integer cell data only
        print("cell_data " + name + "".join(f" {int(v)}" for v in values))
    return 0


def main():
    if len(sys.argv) >= 2 and sys.argv[1] == "--many":
        for path in sys.argv[2:]:
            print(f"file {path}")
            sys.stdout.flush()
            print(f"status {report(path)}")
        return 0
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 3
    return report(sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else None)


if __name__ == "__main__":
    sys.exit(main())
