// Stand-in for decimated-max.obj (MPI's Max Planck bust, decimated; not copied: its origin is
// known but no licence lets us redistribute it): a closed shell of irregular triangles, a
// head-like union of ellipsoids meshed with sizes that vary 10:1 across the surface, in the
// original's bounding box.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Dilate{{0, 0, 0}, {88, 150, 110}}{ Volume{1}; }
Translate{30, -30, 85}{ Volume{1}; }
Sphere(2) = {0, 0, 0, 1};
Dilate{{0, 0, 0}, {40, 45, 55}}{ Volume{2}; }
Translate{80, 60, 120}{ Volume{2}; }
Sphere(3) = {0, 0, 0, 1};
Dilate{{0, 0, 0}, {30, 60, 30}}{ Volume{3}; }
Translate{-20, -140, 60}{ Volume{3}; }
BooleanUnion{ Volume{1}; Delete; }{ Volume{2, 3}; Delete; }
Point(1000) = {120, 60, 150};
Point(1001) = {-40, -150, 40};
Field[1] = Distance; Field[1].PointsList = {1000, 1001};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 1.6; Field[2].SizeMax = 16;
Field[2].DistMin = 10; Field[2].DistMax = 220;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.Algorithm = 1;
