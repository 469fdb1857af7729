// A closed box surface made by Gmsh's built-in kernel by extrusion (nhmd orient's test file):
// a square in z = 0 extruded by 1 along z. Gmsh orients the surfaces of an extrusion as its
// kernel makes them (the base keeps its own normal, +z, which points into the box), so the
// surface mesh is not consistently oriented: `nhmd insert` refuses it until `nhmd orient`.
SetFactory("Built-in");
lc = 0.2;
Point(1) = {0, 0, 0, lc};
Point(2) = {1, 0, 0, lc};
Point(3) = {1, 1, 0, lc};
Point(4) = {0, 1, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
out[] = Extrude {0, 0, 1} { Surface{1}; };
Physical Surface("box", 1) = {1, out[0], out[2], out[3], out[4], out[5]};
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
