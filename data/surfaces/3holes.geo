// Stand-in for libigl's 3holes.off (origin unknown, not copied): a closed genus-3 shell, a
// rounded plate with three round holes, in the original's bounding box.
SetFactory("OpenCASCADE");
Box(1) = {0, 0.2667, 0.4782, 1, 0.4663, 0.3418};
f() = Fillet{1}{1:12}{0.1};
Cylinder(2) = {0.19, 0.50, 0.3, 0, 0, 0.7, 0.085};
Cylinder(3) = {0.50, 0.47, 0.3, 0, 0, 0.7, 0.095};
Cylinder(4) = {0.81, 0.52, 0.3, 0, 0, 0.7, 0.075};
BooleanDifference{ Volume{f(0)}; Delete; }{ Volume{2, 3, 4}; Delete; }
Mesh.MeshSizeMax = 0.03;
Mesh.MeshSizeFromCurvature = 12;
