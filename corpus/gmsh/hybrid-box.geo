// Target: a tet/pyramid/hex box [0,4]^3, OpenCASCADE kernel: the half x < 2 a transfinite
// hex block (4 x 8 x 8 hexahedra, cell size 1/2), the half x > 2 unstructured tetrahedra
// (Delaunay, mesh size 0.6); Gmsh joins the tets to the hex block's quads on the shared face
// x = 2 with pyramids. Boundary triangles and quads, edge lines and corner points in physical
// groups, and the quads of the shared face as an interior group ("interface").
SetFactory("OpenCASCADE");
General.NumThreads = 1;      // one thread: the same mesh on every run
Mesh.Algorithm = 6;          // Frontal-Delaunay surfaces
Mesh.Algorithm3D = 1;        // Delaunay volume (makes the pyramids on quad faces)
Mesh.MeshSizeMin = 0.6;
Mesh.MeshSizeMax = 0.6;
Box(1) = {0, 0, 0, 2, 4, 4};
Box(2) = {2, 0, 0, 2, 4, 4};
v() = BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; };
hex = v(0);
tet = v(1);
hexFaces() = Boundary{ Volume{hex}; };
hexCurves() = Unique(Abs(Boundary{ Surface{hexFaces()}; }));
// 4 cells along x (length 2), 8 along y and z (length 4): cell size 1/2 everywhere.
For i In {0 : #hexCurves() - 1}
  bb() = BoundingBox Curve{hexCurves(i)};
  If (bb(3) - bb(0) > 1)   // along x (OpenCASCADE pads boxes by 1e-7)
    Transfinite Curve{hexCurves(i)} = 5;
  Else
    Transfinite Curve{hexCurves(i)} = 9;
  EndIf
EndFor
Transfinite Surface{hexFaces()};
Recombine Surface{hexFaces()};
Transfinite Volume{hex};
Physical Volume("hex-block", 1) = {hex};
Physical Volume("tet-block", 2) = {tet};
all() = CombinedBoundary{ Volume{hex, tet}; };   // the outer faces only
Physical Surface("outer", 11) = {all()};
shared() = {};
For i In {0 : #hexFaces() - 1}
  bb() = BoundingBox Surface{hexFaces(i)};
  If (bb(0) > 1.5)   // the face x = 2
    shared() += hexFaces(i);
  EndIf
EndFor
Physical Surface("interface", 12) = {shared()};
Physical Curve("edges", 21) = Curve{:};
Physical Point("corners", 31) = Point{:};
