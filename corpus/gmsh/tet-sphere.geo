// Tool: a tetrahedral sphere of radius 0.7 about (2.07, 1.96, 2.04), OpenCASCADE kernel, mesh
// size 0.27; only the volume is in a physical group, so the file holds the tetrahedra alone
// (a volume tool is judged by its 3D cells; nhmd extracts their boundary).
SetFactory("OpenCASCADE");
General.NumThreads = 1;      // one thread: the same mesh on every run
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.MeshSizeMin = 0.27;
Mesh.MeshSizeMax = 0.27;
Sphere(1) = {2.07, 1.96, 2.04, 0.7};
Physical Volume("sphere", 1) = {1};
