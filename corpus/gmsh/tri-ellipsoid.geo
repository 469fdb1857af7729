// Tool: a closed triangle shell, an ellipsoid (OpenCASCADE kernel) of semi-axes 0.85, 0.6, 0.45
// about (1.97, 2.03, 2.06); mesh size 0.18. Only the surface is in a physical group: the file
// holds its triangles alone (a closed-shell tool).
SetFactory("OpenCASCADE");
General.NumThreads = 1;
Mesh.Algorithm = 6;
Mesh.MeshSizeMin = 0.18;
Mesh.MeshSizeMax = 0.18;
Sphere(1) = {0, 0, 0, 1};
Dilate{{0, 0, 0}, {0.85, 0.6, 0.45}} { Volume{1}; }
Translate{1.97, 2.03, 2.06} { Volume{1}; }
Physical Surface("ellipsoid", 1) = Boundary{ Volume{1}; };
