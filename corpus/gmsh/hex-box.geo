// Target: a transfinite hex box [0,4]^3, 12 x 12 x 12 hexahedra (cell size 1/3), built-in kernel,
// with its boundary cells: quads on the six faces, lines on the twelve edges, points at the
// eight corners, each in a physical group (Gmsh then saves exactly the elements of the groups).
n = 13;  // nodes per edge
Point(1) = {0, 0, 0};
Point(2) = {4, 0, 0};
Point(3) = {4, 4, 0};
Point(4) = {0, 4, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = n;
Transfinite Surface{1};
Recombine Surface{1};
out[] = Extrude{0, 0, 4} { Surface{1}; Layers{n - 1}; Recombine; };
// out[0]: top face, out[1]: the volume, out[2..5]: the four side faces
Physical Volume("box", 1) = {out[1]};
Physical Surface("bottom", 11) = {1};
Physical Surface("top", 12) = {out[0]};
Physical Surface("sides", 13) = {out[2], out[3], out[4], out[5]};
Physical Curve("edges", 21) = Curve{:};
Physical Point("corners", 31) = Point{:};
