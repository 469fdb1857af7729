// Target: a recombined prism/hex box [0,4]^3, built-in kernel: the bottom face z = 0 is split
// at x = 2 into a transfinite quad half (x < 2, 5 x 10 quads) and an unstructured triangle half
// (x > 2, mesh size 0.4), and both are extruded to z = 4 in 10 layers with Recombine: hexahedra
// over the quads, prisms over the triangles. Boundary quads and triangles, edge lines and
// corner points in physical groups.
General.NumThreads = 1;      // one thread: the same mesh on every run
Mesh.Algorithm = 6;          // Frontal-Delaunay for the triangle half
Mesh.MeshSizeMin = 0.4;
Mesh.MeshSizeMax = 0.4;
Point(1) = {0, 0, 0};
Point(2) = {2, 0, 0};
Point(3) = {4, 0, 0};
Point(4) = {4, 4, 0};
Point(5) = {2, 4, 0};
Point(6) = {0, 4, 0};
Line(1) = {1, 2};
Line(2) = {2, 5};
Line(3) = {5, 6};
Line(4) = {6, 1};
Line(5) = {2, 3};
Line(6) = {3, 4};
Line(7) = {4, 5};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};      // x < 2: quads
Curve Loop(2) = {5, 6, 7, -2};
Plane Surface(2) = {2};      // x > 2: triangles
Transfinite Curve{1, 3} = 6;
Transfinite Curve{2, 4} = 11;
Transfinite Surface{1};
Recombine Surface{1};
a[] = Extrude{0, 0, 4} { Surface{1}; Layers{10}; Recombine; };
b[] = Extrude{0, 0, 4} { Surface{2}; Layers{10}; Recombine; };
// a[0], b[0]: the top faces; a[1], b[1]: the volumes; then the side faces, one per curve of
// the loop in its order (a[3] and b[5] both come from curve 2: the shared face x = 2, one surface).
Physical Volume("hex-half", 1) = {a[1]};
Physical Volume("prism-half", 2) = {b[1]};
Physical Surface("bottom", 11) = {1, 2};
Physical Surface("top", 12) = {a[0], b[0]};
Physical Surface("sides", 13) = {a[2], a[4], a[5], b[2], b[3], b[4]};
Physical Curve("edges", 21) = Curve{:};
Physical Point("corners", 31) = Point{:};
