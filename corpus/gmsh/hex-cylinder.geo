// Tool: a hexahedral O-grid cylinder, built-in kernel: radius 0.55, length 1.5, its axis tilted
// by 0.3 rad from z about x, its base centred at (1.93, 2.15, 1.3). The disc is a central
// square (half-width 0.25, 4 x 4 quads) and four curved blocks (4 x 3 quads) out to the
// circle, all transfinite and recombined, extruded along the axis in 10 layers with Recombine:
// 10 x (16 + 48) = 640 hexahedra. Only the volume is in a physical group.
General.NumThreads = 1;
R = 0.55;  a = 0.25;  L = 1.5;  t = 0.3;
Point(1) = {0, 0, 0};
Point(2) = {a, a, 0};   Point(3) = {-a, a, 0};   Point(4) = {-a, -a, 0};   Point(5) = {a, -a, 0};
s = R / Sqrt(2);
Point(6) = {s, s, 0};   Point(7) = {-s, s, 0};   Point(8) = {-s, -s, 0};   Point(9) = {s, -s, 0};
Line(1) = {2, 3};  Line(2) = {3, 4};  Line(3) = {4, 5};  Line(4) = {5, 2};     // the square
Circle(5) = {6, 1, 7};  Circle(6) = {7, 1, 8};  Circle(7) = {8, 1, 9};  Circle(8) = {9, 1, 6};
Line(9) = {2, 6};  Line(10) = {3, 7};  Line(11) = {4, 8};  Line(12) = {5, 9};  // the spokes
Curve Loop(1) = {1, 2, 3, 4};      Plane Surface(1) = {1};
Curve Loop(2) = {9, 5, -10, -1};   Plane Surface(2) = {2};
Curve Loop(3) = {10, 6, -11, -2};  Plane Surface(3) = {3};
Curve Loop(4) = {11, 7, -12, -3};  Plane Surface(4) = {4};
Curve Loop(5) = {12, 8, -9, -4};   Plane Surface(5) = {5};
Transfinite Curve{1, 2, 3, 4, 5, 6, 7, 8} = 5;
Transfinite Curve{9, 10, 11, 12} = 4;
Transfinite Surface{1, 2, 3, 4, 5};
Recombine Surface{1, 2, 3, 4, 5};
Rotate{{1, 0, 0}, {0, 0, 0}, t} { Surface{1, 2, 3, 4, 5}; }
Translate{1.93, 2.15, 1.3} { Surface{1, 2, 3, 4, 5}; }
v[] = Extrude{0, -L * Sin(t), L * Cos(t)} { Surface{1, 2, 3, 4, 5}; Layers{10}; Recombine; };
// v[1], v[7], v[13], v[19], v[25]: the five volumes (each extrusion gives top, volume, 4 sides)
Physical Volume("cylinder", 1) = {v[1], v[7], v[13], v[19], v[25]};
