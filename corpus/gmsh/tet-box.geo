// Target: an unstructured tetrahedral box [0,4]^3 (Delaunay, mesh size 0.62), OpenCASCADE
// kernel, with its boundary triangles (one physical group per face), edge lines and corner
// points in physical groups.
SetFactory("OpenCASCADE");
General.NumThreads = 1;      // one thread: the same mesh on every run
Mesh.Algorithm = 6;          // Frontal-Delaunay surfaces
Mesh.Algorithm3D = 1;        // Delaunay volume
Mesh.MeshSizeMin = 0.62;
Mesh.MeshSizeMax = 0.62;
Box(1) = {0, 0, 0, 4, 4, 4};
Physical Volume("box", 1) = {1};
// OpenCASCADE numbers the faces of a box x-, x+, y-, y+, z-, z+.
Physical Surface("xmin", 11) = {1};
Physical Surface("xmax", 12) = {2};
Physical Surface("ymin", 13) = {3};
Physical Surface("ymax", 14) = {4};
Physical Surface("zmin", 15) = {5};
Physical Surface("zmax", 16) = {6};
Physical Curve("edges", 21) = Curve{:};
Physical Point("corners", 31) = Point{:};
