// Stand-in for camelhead.off (Sorkine et al. 2004; not copied: its origin is known but no
// licence lets us redistribute it): an open shell that must be refused as a tool, an
// elongated sphere cut at latitude 50 degrees, whose one boundary loop has 56 edges like
// the original's 56 open edges, in the original's bounding box.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1, -Pi/2, 50*Pi/180, 2*Pi};
Dilate{{0, 0, 0}, {0.26, 0.27, 0.52}}{ Volume{1}; }
Translate{0, -0.06, -0.03}{ Volume{1}; }
rim() = Curve In BoundingBox{-1, -1, 0.2, 1, 1, 1};
Transfinite Curve{rim()} = 57;
Physical Surface("open shell") = {1};
Mesh.MeshSizeMax = 0.02;
