// Two unit boxes side by side, meshed apart (not made coherent), the second moved by d = 1e-9
// along x: the nodes of their common face are duplicated 1e-9 apart (structured meshes, so each
// node of one face has its twin on the other). `nhmd check --tolerance` reports them as
// duplicates (README "Tolerance"); so does `gmsh -check`, within 1e-8 of the bounding box's
// diagonal. Made with `gmsh -3 two-boxes.geo -o two-boxes.msh` (Gmsh 4.8.4).
SetFactory("Built-in");
Geometry.Tolerance = 1e-12;  // below d, so that Gmsh keeps the two boxes apart
n = 4;
d = 1e-9;
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Point(101) = {1 + d, 0, 0}; Point(102) = {2 + d, 0, 0}; Point(103) = {2 + d, 1, 0}; Point(104) = {1 + d, 1, 0};
Line(101) = {101, 102}; Line(102) = {102, 103}; Line(103) = {103, 104}; Line(104) = {104, 101};
Curve Loop(101) = {101, 102, 103, 104};
Plane Surface(101) = {101};
Transfinite Curve{1, 2, 3, 4, 101, 102, 103, 104} = n + 1;
Transfinite Surface{1, 101};
a[] = Extrude {0, 0, 1} { Surface{1}; Layers{n}; };
b[] = Extrude {0, 0, 1} { Surface{101}; Layers{n}; };
Physical Volume("left", 1) = {a[1]};
Physical Volume("right", 2) = {b[1]};
Mesh.MshFileVersion = 4.1;
