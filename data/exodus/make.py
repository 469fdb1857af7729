#!/usr/bin/python3
"""Exodus II files written by another tool than nhmd, for nhmd's tests and corpus: meshio 5.0
(python3-meshio, through python3-netcdf4) writes the mesh; side sets, which meshio does not
write, are added with netCDF4 in Exodus's own layout (dimensions num_side_sets,
num_side_ss<k>; variables ss_status, ss_prop1, elem_ss<k>, side_ss<k>). Run in this folder:
/usr/bin/python3 make.py (deterministic: the same bytes but for meshio's time stamp in the title).

one-of-each.exo  one cell of each linear type (HEX8, WEDGE, PYRAMID, TETRA, QUAD4, TRI3, BAR2),
                 each cell in Exodus's node order with the coordinates of the element-types
                 document's figures, so that every side of the side tables (SIDES below) faces
                 outward; a nodal variable "temperature" and a node set.
hex-box.exo      a hex box [0,4]^3 of 12^3 hexes (cell size 1/3, gmsh/hex-box.msh's grid),
                 six side sets (ids 1..6: z=0, z=4, x=0, x=4, y=0, y=4) and a node set (z = 0).
"""
import meshio
import netCDF4
import numpy as np

# Exodus side tables (1-based local nodes, outward), from the Exodus element-types document.
SIDES = {
    "hexahedron": [(1, 2, 6, 5), (2, 3, 7, 6), (3, 4, 8, 7), (1, 5, 8, 4), (1, 4, 3, 2), (5, 6, 7, 8)],
    "wedge": [(1, 2, 5, 4), (2, 3, 6, 5), (1, 4, 6, 3), (1, 3, 2), (4, 5, 6)],
    "pyramid": [(1, 2, 5), (2, 3, 5), (3, 4, 5), (4, 1, 5), (1, 4, 3, 2)],
    "tetra": [(1, 2, 4), (2, 3, 4), (1, 4, 3), (1, 3, 2)],
}
# The reference cells of the document's figures, in Exodus node order.
CELLS = {
    "hexahedron": [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)],
    "wedge": [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1)],
    "pyramid": [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0.5, 0.5, 1)],
    "tetra": [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)],
    "quad": [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)],
    "triangle": [(0, 0, 0), (1, 0, 0), (0, 1, 0)],
    "line": [(0, 0, 0), (1, 0, 0)],
}


def outward(cell, sides):
    c = np.mean(np.array(cell, dtype=float), axis=0)
    for side in sides:
        p = [np.array(cell[i - 1], dtype=float) for i in side]
        n = np.cross(p[1] - p[0], p[2] - p[0])
        assert np.dot(n, np.mean(p, axis=0) - c) > 0, (cell, side)


def add_side_sets(path, sets):
    """sets: list of (id, [(element 1-based, side 1-based), ...])."""
    with netCDF4.Dataset(path, "a") as nc:
        nc.createDimension("num_side_sets", len(sets))
        status = nc.createVariable("ss_status", "i4", ("num_side_sets",))
        prop = nc.createVariable("ss_prop1", "i4", ("num_side_sets",))
        prop.setncattr("name", "ID")
        for k, (sid, entries) in enumerate(sets):
            status[k] = 1
            prop[k] = sid
            nc.createDimension(f"num_side_ss{k + 1}", len(entries))
            e = nc.createVariable(f"elem_ss{k + 1}", "i4", (f"num_side_ss{k + 1}",))
            s = nc.createVariable(f"side_ss{k + 1}", "i4", (f"num_side_ss{k + 1}",))
            e[:] = [x[0] for x in entries]
            s[:] = [x[1] for x in entries]


def one_of_each():
    points, cells, shift = [], [], 0.0
    for kind, ref in CELLS.items():
        if kind in SIDES:
            outward(ref, SIDES[kind])
        base = len(points)
        points += [(x + shift, y + 0.25 * shift, z + 0.125) for (x, y, z) in ref]
        cells.append((kind, np.array([list(range(base, base + len(ref)))])))
        shift += 2.0
    pts = np.array(points, dtype=float)
    mesh = meshio.Mesh(pts, cells, point_data={"temperature": 300.0 + pts[:, 0]},
                       point_sets={"bottom": np.array([0, 1, 2, 3])})
    meshio.write("one-of-each.exo", mesh)
    # side 6 (top) of the hex, side 5 (top) of the wedge: elements 1 and 2.
    add_side_sets("one-of-each.exo", [(7, [(1, 6), (2, 5)])])


def hex_box():
    n, h = 12, 4.0 / 12
    ids = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)
    pts = np.array([(i * h, j * h, k * h) for k in range(n + 1) for j in range(n + 1) for i in range(n + 1)])
    hexes, where = [], []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                hexes.append([ids(i, j, k), ids(i + 1, j, k), ids(i + 1, j + 1, k), ids(i, j + 1, k),
                              ids(i, j, k + 1), ids(i + 1, j, k + 1), ids(i + 1, j + 1, k + 1), ids(i, j + 1, k + 1)])
                where.append((i, j, k))
    bottom = np.array([v for v in range(len(pts)) if pts[v, 2] == 0.0])
    meshio.write("hex-box.exo", meshio.Mesh(pts, [("hexahedron", np.array(hexes))], point_sets={"z0": bottom}))
    faces = {1: (2, 0, 5), 2: (2, n - 1, 6), 3: (0, 0, 4), 4: (0, n - 1, 2), 5: (1, 0, 1), 6: (1, n - 1, 3)}
    sets = []
    for sid, (axis, layer, side) in faces.items():
        sets.append((sid, [(e + 1, side) for e, w in enumerate(where) if w[axis] == layer]))
    add_side_sets("hex-box.exo", sets)


if __name__ == "__main__":
    one_of_each()
    hex_box()
