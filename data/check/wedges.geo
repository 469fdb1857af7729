// A prism slab for `nhmd check`'s node-order hint (tests/reference/node_order_hint_test.cpp):
// the unit square meshed in triangles (size 0.5) and extruded to z = 1 in 2 layers with
// Recombine, saved by Gmsh 4.8.4 as legacy VTK, then each wedge's nodes put back into Gmsh's
// prism order ({0,2,1,3,5,4} of VTK_WEDGE's; make.sh), as a code writing its Gmsh-ordered
// prisms into a VTK file unchanged would: read as VTK, every wedge is inverted, and would be
// valid in Gmsh's prism order. (Gmsh's own VTK writer gets the order right.)
General.NumThreads = 1;
Mesh.Algorithm = 6;
Mesh.MeshSizeMin = 0.5;
Mesh.MeshSizeMax = 0.5;
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(3) = {1, 1, 0};
Point(4) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
v[] = Extrude{0, 0, 1} { Surface{1}; Layers{2}; Recombine; };
Physical Volume("slab", 1) = {v[1]};
