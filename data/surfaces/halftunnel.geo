// Stand-in for libigl's halftunnel.off (origin unknown, not copied): an open surface of 784
// quads (28 x 28) for a quad surface target, a tunnel (two walls and a half-circle roof)
// extruded along z, in the original's bounding box.
r = 4.3265; cx = -0.5605; ybase = -4.97; yspring = 0.9756 - r; z0 = -6.993; len = 12.295;
Point(1) = {cx - r, ybase, z0};
Point(2) = {cx - r, yspring, z0};
Point(3) = {cx, yspring, z0};
Point(4) = {cx, yspring + r, z0};
Point(5) = {cx + r, yspring, z0};
Point(6) = {cx + r, ybase, z0};
Line(1) = {1, 2};
Circle(2) = {2, 3, 4};
Circle(3) = {4, 3, 5};
Line(4) = {5, 6};
Transfinite Curve{1, 4} = 5;
Transfinite Curve{2, 3} = 11;
s[] = Extrude{0, 0, len}{ Curve{1:4}; Layers{28}; Recombine; };
Physical Surface("tunnel") = {s[1], s[5], s[9], s[13]};
