// Stand-in for libigl's bumpy.off (origin unknown, not copied): a curved, bumpy closed shell,
// a sphere with fourteen spherical bumps (6 on the axes, 8 on the diagonals), in the
// original's bounding box (|x|, |y|, |z| <= 4.378).
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 3.5};
b = 1.0; d = 4.378 - b;
Sphere(2) = { d, 0, 0, b}; Sphere(3) = {-d, 0, 0, b};
Sphere(4) = {0,  d, 0, b}; Sphere(5) = {0, -d, 0, b};
Sphere(6) = {0, 0,  d, b}; Sphere(7) = {0, 0, -d, b};
e = 3.1 / Sqrt(3); r = 0.8;
Sphere(8) = { e,  e,  e, r}; Sphere(9) = {-e,  e,  e, r}; Sphere(10) = { e, -e,  e, r}; Sphere(11) = {-e, -e,  e, r};
Sphere(12) = { e,  e, -e, r}; Sphere(13) = {-e,  e, -e, r}; Sphere(14) = { e, -e, -e, r}; Sphere(15) = {-e, -e, -e, r};
BooleanUnion{ Volume{1}; Delete; }{ Volume{2:15}; Delete; }
Mesh.MeshSizeMax = 0.45;
Mesh.MeshSizeFromCurvature = 10;
