#!/usr/bin/env python3
"""Rewrite an ASCII MSH 4.0 file as binary MSH 4.0, section by section, for nhmd's tests.

Gmsh 4.8 refuses to write binary MSH 4.0 ("Can only write MSH 4.0 format in ASCII mode"),
so the binary test files are this transcription of Gmsh's ASCII ones, in the layout of the
Gmsh 4.0 reference manual ("MSH file format version 4.0"), which meshio 5.0's _gmsh40.py and
PETSc's plexgmsh.c (GmshRead*_v40) read:
  $Entities  4 x unsigned long; per entity int tag, 6 doubles (points too), unsigned long
             numPhysicals, int tags, and (curves, surfaces, volumes) unsigned long numBrep, int tags
  $Nodes     2 x unsigned long; per block int tagEntity, int dimEntity, int parametric,
             unsigned long numNodes; per node int tag, 3 doubles (+ dimEntity doubles if parametric)
  $Elements  2 x unsigned long; per block int tagEntity, int dimEntity, int typeEle,
             unsigned long numElements; per element int tag, int node tags
  $NodeData, $ElementData: the headers in ASCII, then per entry int tag and the doubles
"unsigned long" is 8 bytes (64-bit Linux and macOS, data-size 8). Other sections are copied.
Usage: ascii40_to_binary.py IN OUT [--big-endian]
"""
import struct
import sys

NODES = {1: 2, 2: 3, 3: 4, 4: 4, 5: 8, 6: 6, 7: 5, 15: 1}


def main():
    src, dst = sys.argv[1], sys.argv[2]
    e = ">" if "--big-endian" in sys.argv[3:] else "<"
    lines = open(src).read().split("\n")
    out = bytearray()
    i = 0

    def put(fmt, *v):
        out.extend(struct.pack(e + fmt, *v))

    def text(s):
        out.extend(s.encode())

    while i < len(lines):
        line = lines[i]
        i += 1
        if not line.startswith("$") or line.startswith("$End"):
            continue
        name = line[1:]
        end = lines.index("$End" + name, i)
        body = " ".join(lines[i:end]).split()
        tok = iter(body)
        nxt = lambda: next(tok)
        text(line + "\n")
        if name == "MeshFormat":
            assert body[:3] in (["4", "0", "8"], ["4.0", "0", "8"]), body
            text("4 1 8\n")
            put("i", 1)
            text("\n")
        elif name == "Entities":
            counts = [int(nxt()) for _ in range(4)]
            put("4Q", *counts)
            for d in range(4):
                for _ in range(counts[d]):
                    put("i", int(nxt()))
                    put("6d", *[float(nxt()) for _ in range(6)])
                    for _ in range(1 if d == 0 else 2):  # physicals, then the bounding entities
                        n = int(nxt())
                        put("Q", n)
                        put(f"{n}i", *[int(nxt()) for _ in range(n)])
            text("\n")
        elif name == "Nodes":
            blocks, total = int(nxt()), int(nxt())
            put("2Q", blocks, total)
            for _ in range(blocks):
                tag, dim, param, n = (int(nxt()) for _ in range(4))
                put("3i", tag, dim, param)
                put("Q", n)
                for _ in range(n):
                    put("i", int(nxt()))
                    put(f"{3 + (dim if param else 0)}d", *[float(nxt()) for _ in range(3 + (dim if param else 0))])
            text("\n")
        elif name == "Elements":
            blocks, total = int(nxt()), int(nxt())
            put("2Q", blocks, total)
            for _ in range(blocks):
                tag, dim, typ, n = (int(nxt()) for _ in range(4))
                put("3i", tag, dim, typ)
                put("Q", n)
                for _ in range(n):
                    put(f"{1 + NODES[typ]}i", *[int(nxt()) for _ in range(1 + NODES[typ])])
            text("\n")
        elif name in ("NodeData", "ElementData"):
            j = i
            ns = int(lines[j]); j += 1 + ns
            nr = int(lines[j]); j += 1 + nr
            ni = int(lines[j]); ints = [int(lines[j + 1 + k]) for k in range(ni)]; j += 1 + ni
            text("\n".join(lines[i:j]) + "\n")
            comps, entries = ints[1], ints[2]
            for k in range(entries):
                v = lines[j + k].split()
                assert len(v) == 1 + comps, v
                put("i", int(v[0]))
                put(f"{comps}d", *[float(x) for x in v[1:]])
            text("\n")
        else:
            text("\n".join(lines[i:end]) + "\n")
        text("$End" + name + "\n")
        i = end + 1
    open(dst, "wb").write(bytes(out))


main()
