// One mesh with a planted invalid cell and a planted node fault, in files whose own numbering
// is not the position (issues 11 and 17): the messages of `nhmd check` and `nhmd insert` must
// name the offenders by the file's numbers. Three tets (A valid, B inverted, C valid); C's
// first node lies on A's node (1, 0, 0) under another id (coincident nodes). Header-only.
//
// Positions (0-based, file order) and the file's numbers:
//   node  position:  0    1    2    3    4    5    6    7    8    9    10   11
//   MSH tag:         1003 1001 1007 1002 1005 1020 1011 1004 1030 1006 1008 1009  (sparse, unordered)
//   MEDIT vertex:    1..12 (then the triangle's 13..15)          VTK point: = position
//   cell  A, B, C:   MSH element tags 507, 502, 511 (positions 0, 1, 2)
//                    MEDIT: a triangle first (Triangles 1, position 0), then Tetrahedra 1, 2, 3
//                    (positions 1, 2, 3); VTK: a vertex cell first (file cell 0, dropped), then
//                    file cells 1, 2, 3 (positions 0, 1, 2)
#pragma once
#include <string>

namespace nhmd::test::file_ids {

inline const char* const msh41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 12 1001 1030
3 1 0 12
1003
1001
1007
1002
1005
1020
1011
1004
1030
1006
1008
1009
0 0 0
1 0 0
0 1 0
0 0 1
3 0 0
4 0 0
3 1 0
3 0 1
1 0 0
2 0 0
1 1 0
1 0 1
$EndNodes
$Elements
1 3 502 511
3 1 4 3
507 1003 1001 1007 1002
502 1005 1011 1020 1004
511 1030 1006 1008 1009
$EndElements
)";

inline const char* const msh22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
12
1003 0 0 0
1001 1 0 0
1007 0 1 0
1002 0 0 1
1005 3 0 0
1020 4 0 0
1011 3 1 0
1004 3 0 1
1030 1 0 0
1006 2 0 0
1008 1 1 0
1009 1 0 1
$EndNodes
$Elements
3
507 4 2 0 1 1003 1001 1007 1002
502 4 2 0 1 1005 1011 1020 1004
511 4 2 0 1 1030 1006 1008 1009
$EndElements
)";

inline const char* const medit = R"(MeshVersionFormatted 2
Dimension 3
Vertices
15
0 0 0 0
1 0 0 0
0 1 0 0
0 0 1 0
3 0 0 0
4 0 0 0
3 1 0 0
3 0 1 0
1 0 0 0
2 0 0 0
1 1 0 0
1 0 1 0
10 0 0 0
11 0 0 0
10 1 0 0
Triangles
1
13 14 15 0
Tetrahedra
3
1 2 3 4 0
5 7 6 8 0
9 10 11 12 0
End
)";

inline const char* const vtk = R"(# vtk DataFile Version 4.2
three tets after a vertex cell
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 12 double
0 0 0
1 0 0
0 1 0
0 0 1
3 0 0
4 0 0
3 1 0
3 0 1
1 0 0
2 0 0
1 1 0
1 0 1
CELLS 4 17
1 0
4 0 1 2 3
4 4 6 5 7
4 8 9 10 11
CELL_TYPES 4
1
10
10
10
)";

/// What the messages must say, per file.
struct Expected {
  const char* file;        // file name to write the text to
  const char* text;        // its content (nullptr: made by `nhmd convert` from `from`)
  const char* from;        // for converted files: the source file name
  const char* convert_options;
  const char* bad_cell;    // the inverted tet B
  long long bad_cell_id;   // its file number (JSON cell_ids)
  unsigned bad_cell_position;
  const char* node_a;      // the coincident nodes, in position order
  const char* node_b;
  long long node_a_id, node_b_id;
};

inline const Expected cases[] = {
    {"ids41.msh", msh41, nullptr, nullptr, "element 502 (position 1)", 502, 1, "node 1001 (position 1)",
     "node 1030 (position 8)", 1001, 1030},
    {"ids22.msh", msh22, nullptr, nullptr, "element 502 (position 1)", 502, 1, "node 1001 (position 1)",
     "node 1030 (position 8)", 1001, 1030},
    {"ids41b.msh", nullptr, "ids22.msh", "--binary", "element 502 (position 1)", 502, 1, "node 1001 (position 1)",
     "node 1030 (position 8)", 1001, 1030},
    {"ids22b.msh", nullptr, "ids41.msh", "--binary --msh-version 2.2", "element 502 (position 1)", 502, 1,
     "node 1001 (position 1)", "node 1030 (position 8)", 1001, 1030},
    {"ids.mesh", medit, nullptr, nullptr, "Tetrahedra 2 (position 2)", 2, 2, "vertex 2 (position 1)",
     "vertex 9 (position 8)", 2, 9},
    {"ids.vtk", vtk, nullptr, nullptr, "cell 2 (position 1)", 2, 1, "point 1", "point 8", 1, 8},
};

}  // namespace nhmd::test::file_ids
