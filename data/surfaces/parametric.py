#!/usr/bin/env python3
"""Writes the two parametric stand-ins of data/surfaces (deterministic, 6 decimals):
  sphere.obj    a UV sphere of radius 0.7 about y, 20 sectors x 20 stacks: 760 triangles
  cylinder.obj  a cylinder of radius 1 about y, |y| <= 1.425313, 20 sectors x 10 stacks:
                200 quads and two 20-gon caps (polygons with more than four sides)
Both outward (counter-clockwise seen from outside). Usage: parametric.py OUTDIR
"""
import math
import os
import sys


def ring_point(radius, y, j, sectors):
    a = 2 * math.pi * j / sectors  # azimuth, from +x towards +z
    return (radius * math.cos(a), y, radius * math.sin(a))


def write_obj(path, header, points, faces):
    with open(path, "w") as out:
        out.write(f"# {header}\n# made by data/surfaces/parametric.py\n")
        for p in points:
            out.write("v " + " ".join("%.6f" % (round(c, 6) + 0.0) for c in p) + "\n")
        for f in faces:
            out.write("f " + " ".join(str(v + 1) for v in f) + "\n")


def sphere(path, radius=0.7, sectors=20, stacks=20):
    points, faces = [], []
    for k in range(1, stacks):  # rings from the -y pole up
        t = math.pi * k / stacks
        for j in range(sectors):
            points.append(ring_point(radius * math.sin(t), -radius * math.cos(t), j, sectors))
    south, north = len(points), len(points) + 1
    points += [(0.0, -radius, 0.0), (0.0, radius, 0.0)]
    ring = lambda k, j: k * sectors + j % sectors
    for j in range(sectors):
        faces.append((south, ring(0, j), ring(0, j + 1)))
        for k in range(stacks - 2):
            faces.append((ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)))
            faces.append((ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)))
        faces.append((ring(stacks - 2, j), north, ring(stacks - 2, j + 1)))
    write_obj(path, "UV sphere, radius 0.7, 20 x 20", points, faces)


def cylinder(path, radius=1.0, half=1.425313, sectors=20, stacks=10):
    points, faces = [], []
    for k in range(stacks + 1):
        for j in range(sectors):
            points.append(ring_point(radius, -half + 2 * half * k / stacks, j, sectors))
    ring = lambda k, j: k * sectors + j % sectors
    for k in range(stacks):
        for j in range(sectors):
            faces.append((ring(k, j), ring(k + 1, j), ring(k + 1, j + 1), ring(k, j + 1)))
    faces.append(tuple(ring(0, j) for j in range(sectors)))
    faces.append(tuple(ring(stacks, j) for j in reversed(range(sectors))))
    write_obj(path, "cylinder, radius 1, 20 x 10 quads, two 20-gon caps", points, faces)


out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
sphere(os.path.join(out, "sphere.obj"))
cylinder(os.path.join(out, "cylinder.obj"))
