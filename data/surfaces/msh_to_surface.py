#!/usr/bin/env python3
"""Gmsh MSH 2.2 ASCII surface -> OFF or OBJ (by OUT's extension), for the stand-in surfaces of data/surfaces.

Keeps the triangles and quads (Gmsh types 2 and 3) and the nodes they use (renumbered in
Gmsh's node order), coordinates as Gmsh printed them. Gmsh orients each CAD face's mesh by
that face's own parametrisation, so the shell's faces need not agree: the cells are made
consistently oriented across shared edges (a breadth-first walk per connected sheet), then
each closed sheet is turned outward (positive enclosed volume). Fails on a non-manifold edge.
Usage: msh_to_surface.py IN.msh OUT.off|OUT.obj
"""
import sys
from collections import defaultdict, deque


def read_msh22(path):
    lines = open(path).read().split("\n")
    i = 0
    nodes, cells = {}, []
    while i < len(lines):
        if lines[i] == "$Nodes":
            n = int(lines[i + 1])
            for k in range(n):
                t = lines[i + 2 + k].split()
                nodes[int(t[0])] = t[1:4]
            i += n + 2
        elif lines[i] == "$Elements":
            n = int(lines[i + 1])
            for k in range(n):
                t = [int(x) for x in lines[i + 2 + k].split()]
                if t[1] in (2, 3):
                    cells.append(t[3 + t[2]:])
            i += n + 2
        else:
            i += 1
    return nodes, cells


def orient(cells, coords):
    edge_cells = defaultdict(list)
    for c, cell in enumerate(cells):
        for j in range(len(cell)):
            edge_cells[frozenset((cell[j], cell[(j + 1) % len(cell)]))].append(c)
    for e, cs in edge_cells.items():
        if len(cs) > 2:
            sys.exit(f"non-manifold edge {sorted(e)}")

    def directed(cell, a, b):  # True if the cell walks a -> b
        k = len(cell)
        return any(cell[j] == a and cell[(j + 1) % k] == b for j in range(k))

    seen = [False] * len(cells)
    for start in range(len(cells)):
        if seen[start]:
            continue
        seen[start] = True
        sheet, queue, closed = [start], deque([start]), True
        while queue:
            c = queue.popleft()
            cell = cells[c]
            for j in range(len(cell)):
                a, b = cell[j], cell[(j + 1) % len(cell)]
                others = [o for o in edge_cells[frozenset((a, b))] if o != c]
                if not others:
                    closed = False
                for o in others:
                    if not seen[o]:
                        if directed(cells[o], a, b):  # same direction: flip the neighbour
                            cells[o].reverse()
                        seen[o] = True
                        sheet.append(o)
                        queue.append(o)
        if closed:
            vol6 = 0.0
            for c in sheet:
                p = [coords[v] for v in cells[c]]
                for j in range(1, len(p) - 1):
                    a, b, d = p[0], p[j], p[j + 1]
                    vol6 += (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
                             + a[2] * (b[0] * d[1] - b[1] * d[0]))
            if vol6 < 0:
                for c in sheet:
                    cells[c].reverse()


def main():
    nodes, cells = read_msh22(sys.argv[1])
    used = sorted({v for c in cells for v in c})
    new_id = {v: k for k, v in enumerate(used)}
    coords = {v: [float(x) for x in nodes[v]] for v in used}
    orient(cells, coords)
    with open(sys.argv[2], "w") as out:
        if sys.argv[2].endswith(".obj"):
            out.write("# made by data/surfaces/msh_to_surface.py from a Gmsh mesh\n")
            for v in used:
                out.write("v " + " ".join(nodes[v]) + "\n")
            for c in cells:
                out.write("f " + " ".join(str(new_id[v] + 1) for v in c) + "\n")
            return
        out.write(f"OFF\n{len(used)} {len(cells)} 0\n")
        for v in used:
            out.write(" ".join(nodes[v]) + "\n")
        for c in cells:
            out.write(f"{len(c)} " + " ".join(str(new_id[v]) for v in c) + "\n")

main()
